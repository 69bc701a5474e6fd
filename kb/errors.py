"""The knowledge base's errors; every message is for a person: the file, the problem, the fix."""

from __future__ import annotations

from pathlib import Path


class KnowledgeBaseError(ValueError):
    """A request the KB cannot honour (unknown entity, unusable file); for a person."""


class KnowledgeBaseInUse(KnowledgeBaseError):
    """Another process holds the KB for a task."""

    def __init__(self, path: str | Path, pid: int | None, wait_s: float) -> None:
        holder = f"pid {pid}" if pid is not None else "another process"
        super().__init__(
            f"the knowledge base {path} is in use by {holder} (a task is running on it;"
            f" waited {wait_s:g} s): wait for that task to end, or give another --kb"
        )
        self.pid = pid


def reset_fix(path: str | Path) -> str:
    """Return the advice for a damaged or outdated KB file of ours."""
    return (
        f"`semplan kb reset --kb {path}` starts it afresh from the world (forgetting what"
        " the robot learnt), or move the file away to keep it"
    )


def damaged(path: str | Path, problem: str) -> KnowledgeBaseError:
    """Return the error for a KB file of ours whose content semplan cannot trust."""
    return KnowledgeBaseError(f"the knowledge base {path} is damaged: {problem}; {reset_fix(path)}")
