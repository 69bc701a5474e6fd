"""One process holds a KB file for a task: an flock on ``F.lock`` beside it.

The kernel drops an flock when its holder dies, even by SIGKILL, so a killed task
never leaves the KB locked. The lock file stays (deleting it would let two processes
lock two different files of one name); it holds the holder's pid for the message a
second process gets. SQLite's own locks guard each transaction; this one guards a
whole task, so two tasks never interleave their beliefs about one robot.
"""

from __future__ import annotations

import fcntl
import os
import time
from pathlib import Path

from kb.errors import KnowledgeBaseError, KnowledgeBaseInUse

HOLD_WAIT_S = 3.0
"""How long a second process waits for a held KB before it says who holds it."""

_POLL_S = 0.05


def lock_path(path: Path) -> Path:
    return path.with_name(path.name + ".lock")


class TaskLock:
    """An exclusive hold on one KB file, taken with ``acquire`` and given up with ``release``."""

    def __init__(self, path: Path, wait_s: float = HOLD_WAIT_S) -> None:
        self.path = path
        self.wait_s = wait_s
        self._fd: int | None = None

    @property
    def held(self) -> bool:
        return self._fd is not None

    def acquire(self) -> None:
        """Take the hold, waiting up to ``wait_s``; raise KnowledgeBaseInUse naming the holder."""
        if self._fd is not None:
            return
        try:
            fd = os.open(lock_path(self.path), os.O_RDWR | os.O_CREAT, 0o644)
        except OSError as error:
            raise KnowledgeBaseError(
                f"cannot lock the knowledge base {self.path} ({error.strerror}):"
                " give a --kb in a folder semplan may write"
            ) from None
        deadline = time.monotonic() + self.wait_s
        while True:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except BlockingIOError:
                if time.monotonic() >= deadline:
                    holder = _read_pid(fd)
                    os.close(fd)
                    raise KnowledgeBaseInUse(self.path, holder, self.wait_s) from None
                time.sleep(_POLL_S)
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
        self._fd = fd

    def release(self) -> None:
        fd, self._fd = self._fd, None
        if fd is not None:
            fcntl.flock(fd, fcntl.LOCK_UN)
            os.close(fd)


def _read_pid(fd: int) -> int | None:
    text = os.pread(fd, 32, 0).decode(errors="replace").strip()
    return int(text) if text.isdigit() else None
