"""The knowledge panel: what the robot believes (saw) apart from what it only assumes.

A LinesView: only the lines in sight are rendered. The default house alone has a few
hundred beliefs, and as one Static each update rendered all of them on the event loop
(230 ms at a time, measured by benchmarks/chat_stall_bench.py).
"""

from __future__ import annotations

import textwrap
from typing import ClassVar

from textual import events
from textual.geometry import Size

from chatbot.tui.lines import LinesView

BELIEFS_HEADING = "Believed (seen)"
ASSUMPTIONS_HEADING = "Assumed (told or guessed, not seen)"
MIN_WIDTH = 16


class KnowledgePanel(LinesView, can_focus=True):
    """Beliefs first, then assumptions, each under its own heading and style."""

    BORDER_TITLE = "Knowledge"
    COMPONENT_CLASSES: ClassVar[set[str]] = {
        "knowledge--heading",
        "knowledge--belief",
        "knowledge--assumption",
        "knowledge--empty",
    }

    def __init__(self, *, id: str | None = None, classes: str | None = None) -> None:
        super().__init__(id=id, classes=classes)
        self.beliefs: tuple[str, ...] = ()
        self.assumptions: tuple[str, ...] = ()
        self._lines: list[tuple[str, str]] = []
        self._layout_lines()

    def show(self, beliefs: tuple[str, ...], assumptions: tuple[str, ...]) -> None:
        self.beliefs, self.assumptions = beliefs, assumptions
        self._layout_lines()
        self.refresh()

    def on_resize(self, _event: events.Resize) -> None:
        self._layout_lines()

    def _layout_lines(self) -> None:
        """Lay the text out as (component class, text) lines, blank between the parts,
        each wrapped to the panel's width: nothing to scroll sideways for."""
        width = max(self.scrollable_content_region.width, MIN_WIDTH)
        lines = _wrapped("knowledge--heading", BELIEFS_HEADING, width)
        lines += _listing("●", self.beliefs, "knowledge--belief", "nothing yet", width)
        lines += [("", "")] + _wrapped("knowledge--heading", ASSUMPTIONS_HEADING, width)
        lines += _listing("?", self.assumptions, "knowledge--assumption", "nothing", width)
        self._lines = lines
        self.virtual_size = Size(width, len(lines))

    def line_at(self, index: int) -> tuple[str, str] | None:
        return self._lines[index] if 0 <= index < len(self._lines) else None


def _listing(
    glyph: str, items: tuple[str, ...], component: str, empty: str, width: int
) -> list[tuple[str, str]]:
    if not items:
        return [("knowledge--empty", empty)]
    return [line for item in items for line in _wrapped(component, f"{glyph} {item}", width)]


def _wrapped(component: str, text: str, width: int) -> list[tuple[str, str]]:
    return [(component, line) for line in textwrap.wrap(text, width, subsequent_indent="  ")]
