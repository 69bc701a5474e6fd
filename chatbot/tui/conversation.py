"""The conversation: the person's lines, the robot's lines and questions, notes, errors."""

from __future__ import annotations

from enum import StrEnum

from textual.containers import VerticalScroll
from textual.content import Content
from textual.widgets import Static

MAX_LINES = 400
"""Older lines scroll away for good: a long session must not grow the screen forever."""


class Speaker(StrEnum):
    """Who a conversation line is from; also its CSS class."""

    USER = "user"
    """The person at the keyboard."""
    ROBOT = "robot"
    """The robot talking (answers, reports, questions)."""
    NOTE = "note"
    """The chat itself: hints, help, what it did with odd input."""
    ERROR = "error"
    """Something failed; the session goes on."""


_PREFIX = {Speaker.USER: "you", Speaker.ROBOT: "robot", Speaker.NOTE: "·", Speaker.ERROR: "!"}


class ChatLine(Static):
    """One line of the conversation, never read as markup."""

    def __init__(self, speaker: Speaker, text: str) -> None:
        super().__init__(Content(f"{_PREFIX[speaker]}: {text}"), classes=speaker.value)
        self.speaker = speaker
        self.text = text


class Conversation(VerticalScroll, can_focus=False):
    """The scrolling conversation; keeps the newest MAX_LINES lines in view."""

    def add(self, speaker: Speaker, text: str) -> ChatLine:
        """Append a line, drop the oldest past MAX_LINES, and scroll to the end."""
        line = ChatLine(speaker, text)
        self.mount(line)
        excess = len(self.children) - MAX_LINES
        if excess > 0:
            self.remove_children(list(self.children[:excess]))
        self.scroll_end(animate=False)
        return line

    def add_question(self, text: str, choices: tuple[str, ...]) -> ChatLine:
        """Append a robot question with its numbered choices written out."""
        numbered = "  ".join(f"{n}) {choice}" for n, choice in enumerate(choices, 1))
        line = self.add(Speaker.ROBOT, f"{text}  {numbered}" if choices else text)
        line.add_class("question")
        return line

    def lines(self) -> tuple[tuple[Speaker, str], ...]:
        """Return ``(speaker, text)`` for every line shown, oldest first."""
        return tuple((line.speaker, line.text) for line in self.query(ChatLine))
