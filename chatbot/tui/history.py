"""The input line's history: up and down walk through what was typed, like a shell."""

from __future__ import annotations


class InputHistory:
    """Lines entered, oldest first, and a cursor for browsing them (not thread-safe)."""

    def __init__(self, limit: int = 200) -> None:
        if limit < 1:
            raise ValueError(f"history limit must be >= 1, got {limit}")
        self._limit = limit
        self._lines: list[str] = []
        self._cursor = 0
        self._draft = ""

    @property
    def lines(self) -> tuple[str, ...]:
        return tuple(self._lines)

    def add(self, line: str) -> None:
        """Remember ``line`` (not blanks, not a repeat of the last) and stop browsing."""
        if line.strip() and (not self._lines or self._lines[-1] != line):
            self._lines.append(line)
            del self._lines[: -self._limit]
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
