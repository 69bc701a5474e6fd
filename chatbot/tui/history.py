"""The input line's history: up and down walk through what was typed, like a shell.

With a file (the chat's is $XDG_STATE_HOME/semplan/history) the lines outlive the run:
each is appended as it is entered, and the newest ``limit`` are read back next time.
A file that cannot be read or written costs the history across runs, never the chat.
"""

from __future__ import annotations

import contextlib
from pathlib import Path


class InputHistory:
    """Lines entered, oldest first, and a cursor for browsing them (not thread-safe)."""

    def __init__(self, limit: int = 200, path: Path | None = None) -> None:
        if limit < 1:
            raise ValueError(f"history limit must be >= 1, got {limit}")
        self._limit = limit
        self._path = path
        self._lines: list[str] = _read(path)[-limit:] if path is not None else []
        self._cursor = len(self._lines)
        self._draft = ""

    @property
    def lines(self) -> tuple[str, ...]:
        return tuple(self._lines)

    def add(self, line: str) -> None:
        """Remember ``line`` (not blanks, not a repeat of the last) and stop browsing."""
        line = " ".join(line.splitlines())  # one entry, one line of the file
        if line.strip() and (not self._lines or self._lines[-1] != line):
            self._lines.append(line)
            del self._lines[: -self._limit]
            self._keep(line)
        self._cursor = len(self._lines)
        self._draft = ""

    def previous(self, current: str) -> str:
        """Return the line before the cursor; ``current`` is kept as the draft to come back to."""
        if self._cursor == len(self._lines):
            self._draft = current
        if self._cursor == 0:
            return self._lines[0] if self._lines else current
        self._cursor -= 1
        return self._lines[self._cursor]

    def next(self) -> str:
        """Return the line after the cursor, or the draft when past the newest."""
        if self._cursor >= len(self._lines):
            return self._draft
        self._cursor += 1
        return self._lines[self._cursor] if self._cursor < len(self._lines) else self._draft

    def _keep(self, line: str) -> None:
        if self._path is None:
            return
        with contextlib.suppress(OSError):
            self._path.parent.mkdir(parents=True, exist_ok=True)
            if len(_read(self._path)) >= 2 * self._limit:
                # rewritten now and then, so the file stays about ``limit`` lines long
                self._path.write_text("".join(f"{kept}\n" for kept in self._lines), "utf-8")
            else:
                with self._path.open("a", encoding="utf-8") as file:
                    file.write(f"{line}\n")


def _read(path: Path | None) -> list[str]:
    if path is None:
        return []
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError:
        return []
    return [line for line in text.splitlines() if line.strip()]
