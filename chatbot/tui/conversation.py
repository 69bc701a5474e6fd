"""The conversation: the person's lines, the robot's lines and questions, notes, errors.

A RichLog, not a widget per line: mounting a widget relayouts the whole column, which
costs milliseconds per line while the robot reports; a log appends rendered strips.
Each line's style comes from a component class, so the colours stay in semplan.tcss.
"""

from __future__ import annotations

from collections import deque
from enum import StrEnum
from typing import ClassVar

from rich.text import Text
from textual import events
from textual.widgets import RichLog

MAX_LINES = 400
"""Older lines scroll away for good: a long session must not grow the screen forever."""


class Speaker(StrEnum):
    """Who a conversation line is from."""

    USER = "user"
    """The person at the keyboard."""
    ROBOT = "robot"
    """The robot talking (answers, reports, questions)."""
    NOTE = "note"
    """The chat itself: hints, help, what it did with odd input."""
    ERROR = "error"
    """Something failed; the session goes on."""


class Tone(StrEnum):
    """How a robot line reads, beyond who said it."""

    QUESTION = "question"
    SUCCESS = "success"
    FAILURE = "failure"


_PREFIX = {
    Speaker.USER: "you: ",
    Speaker.ROBOT: "robot: ",
    Speaker.NOTE: "",
    Speaker.ERROR: "error: ",
}


class Conversation(RichLog, can_focus=False):
    """The scrolling conversation; keeps the newest MAX_LINES lines."""

    COMPONENT_CLASSES: ClassVar[set[str]] = {f"conversation--{name}" for name in [*Speaker, *Tone]}

    def __init__(self, *, id: str | None = None) -> None:
        super().__init__(id=id, wrap=True, min_width=10, max_lines=2 * MAX_LINES * 4)
        self._entries: deque[tuple[Speaker, str, Tone | None]] = deque(maxlen=MAX_LINES)
        self._wrapped_at = 0

    def add(self, speaker: Speaker, text: str, tone: Tone | None = None) -> None:
        """Append a line (with a blank line after it) and scroll to the end."""
        self._entries.append((speaker, text, tone))
        self._write(speaker, text, tone)

    def _write(self, speaker: Speaker, text: str, tone: Tone | None) -> None:
        style = self.get_component_rich_style(f"conversation--{tone or speaker}")
        self.write(Text(_PREFIX[speaker] + text, style=style))
        self.write(Text(""))

    def on_resize(self, event: events.Resize) -> None:
        # A log keeps lines wrapped at the width they were written at; when a panel is
        # hidden or shown, write them again so they fill the new width.
        width = event.size.width
        if self._wrapped_at and width != self._wrapped_at:
            self.clear()
            for entry in self._entries:
                self._write(*entry)
        self._wrapped_at = width

    def add_question(self, text: str, choices: tuple[str, ...]) -> None:
        """Append a robot question with its numbered choices written out."""
        numbered = "  ".join(f"{n}) {choice}" for n, choice in enumerate(choices, 1))
        self.add(Speaker.ROBOT, f"{text}  {numbered}" if choices else text, Tone.QUESTION)

    def entries(self) -> tuple[tuple[Speaker, str], ...]:
        """Return ``(speaker, text)`` for the lines kept, oldest first."""
        return tuple((speaker, text) for speaker, text, _ in self._entries)
