"""The conversation: the person's lines, the robot's lines and questions, notes, errors.

A LinesView, not a widget per line nor a RichLog: mounting a widget relayouts the
whole column, and a RichLog bakes each line's colours in when it is written, so a new
theme left the old lines in the old one. Here each entry keeps its text and who said
it; the lines are wrapped to the width on a resize and styled when drawn, so the whole
conversation is kept, takes the theme in force, and only the lines in sight cost.
The same line said again and again (a replan's chatter) is one entry with a count.
"""

from __future__ import annotations

import textwrap
from dataclasses import dataclass
from enum import StrEnum
from typing import ClassVar

from textual import events
from textual.geometry import Size

from chatbot.tui.lines import LinesView

MIN_WRAP = 10
"""Narrower than this, lines are cut rather than wrapped a word a row."""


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


@dataclass
class Entry:
    """One line of the conversation, said ``count`` times in a row."""

    speaker: Speaker
    text: str
    tone: Tone | None = None
    count: int = 1

    @property
    def shown(self) -> str:
        times = f" (×{self.count})" if self.count > 1 else ""
        return _PREFIX[self.speaker] + self.text + times

    @property
    def component(self) -> str:
        return f"conversation--{self.tone or self.speaker}"


class Conversation(LinesView, can_focus=True):
    """The scrolling conversation, every entry of it; follows the end unless scrolled up."""

    COMPONENT_CLASSES: ClassVar[set[str]] = {f"conversation--{name}" for name in [*Speaker, *Tone]}

    def __init__(self, *, id: str | None = None) -> None:
        super().__init__(id=id)
        self._entries: list[Entry] = []
        self._lines: list[tuple[int, str]] = []
        """What is drawn: (entry index, or -1 for the blank after an entry, text)."""
        self._first_line: list[int] = []
        self._wrapped_at = 0
        self._following = True
        """Whether the view keeps to the end: False once the person scrolls up, True again
        at the end. Kept, not read off the scroll offset: a screen that got shorter leaves
        the offset short of the new end, and the newest lines would fall out of sight."""

    # -- what is said --------------------------------------------------------------------

    def add(self, speaker: Speaker, text: str, tone: Tone | None = None) -> None:
        """Append a line (the last one counted again if it is the same); keep to the end
        if the view was there."""
        following = self._following
        last = self._entries[-1] if self._entries else None
        if last is not None and (last.speaker, last.text, last.tone) == (speaker, text, tone):
            last.count += 1
            del self._lines[self._first_line.pop() :]
        else:
            self._entries.append(Entry(speaker, text, tone))
        self._lay_out_entry(len(self._entries) - 1)
        self._sync_size()
        if following:
            self._follow()
        self.refresh()

    def add_question(self, text: str, choices: tuple[str, ...]) -> None:
        """Append a robot question with its numbered choices written out."""
        numbered = "  ".join(f"{n}) {choice}" for n, choice in enumerate(choices, 1))
        self.add(Speaker.ROBOT, f"{text}  {numbered}" if choices else text, Tone.QUESTION)

    def entries(self) -> tuple[tuple[Speaker, str], ...]:
        """Return ``(speaker, text)`` for every entry, oldest first (a repeat once)."""
        return tuple((entry.speaker, entry.text) for entry in self._entries)

    def counted_entries(self) -> tuple[Entry, ...]:
        return tuple(Entry(e.speaker, e.text, e.tone, e.count) for e in self._entries)

    def last_from(self, speaker: Speaker) -> str | None:
        """Return the text of the newest entry by ``speaker``, if any."""
        return next((e.text for e in reversed(self._entries) if e.speaker is speaker), None)

    def find(self, words: str) -> list[int]:
        """Return the indices of the entries containing ``words`` (any case)."""
        needle = words.casefold()
        return [i for i, e in enumerate(self._entries) if needle in e.shown.casefold()]

    def show_end(self) -> None:
        """Scroll to the end and keep to it: the person sent a line, as in a chat app the
        answer to it (or why it was refused) is what they look for next."""
        self._follow()

    def scroll_to_entry(self, index: int) -> None:
        """Bring entry ``index`` into sight at the top."""
        if 0 <= index < len(self._first_line):
            self.scroll_to(y=self._first_line[index], animate=False)

    # -- layout --------------------------------------------------------------------------

    def on_resize(self, _event: events.Resize) -> None:
        following = self._following
        width = self._width()
        if width != self._wrapped_at:
            self._wrapped_at = width
            self._lines, self._first_line = [], []
            for index in range(len(self._entries)):
                self._lay_out_entry(index)
            self._sync_size()
        if following:
            self._follow()

    def watch_scroll_y(self, old_value: float, new_value: float) -> None:
        super().watch_scroll_y(old_value, new_value)
        self._following = new_value >= self.max_scroll_y

    def _width(self) -> int:
        return max(self.scrollable_content_region.width, MIN_WRAP)

    def _lay_out_entry(self, index: int) -> None:
        width = self._wrapped_at or self._width()
        self._first_line.append(len(self._lines))
        for paragraph in self._entries[index].shown.split("\n"):
            # help text is indented on purpose: keep leading spaces, wrap under them
            indent = " " * (len(paragraph) - len(paragraph.lstrip(" ")))
            wrapped = textwrap.wrap(
                paragraph, width, subsequent_indent=indent + "  " if indent else ""
            )
            self._lines += [(index, text) for text in wrapped or [""]]
        self._lines.append((-1, ""))

    def _sync_size(self) -> None:
        self.virtual_size = Size(self._wrapped_at or self._width(), len(self._lines))

    def _follow(self) -> None:
        # force: the scrollbar that would allow the scroll appears only at the next layout
        self.scroll_to(y=self.max_scroll_y, animate=False, force=True, immediate=True)

    def line_at(self, index: int) -> tuple[str, str] | None:
        if not 0 <= index < len(self._lines):
            return None
        entry, text = self._lines[index]
        return ("" if entry < 0 else self._entries[entry].component, text)
