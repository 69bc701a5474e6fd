"""The knowledge panel: what the robot believes (saw) apart from what it only assumes.

A line-API scroll view: only the lines in sight are rendered. The default house alone
has a few hundred beliefs, and as one Static each update rendered all of them on the
event loop (230 ms at a time, measured by benchmarks/chat_stall_bench.py).
"""

from __future__ import annotations

from typing import ClassVar

from rich.segment import Segment
from textual.geometry import Size
from textual.scroll_view import ScrollView
from textual.strip import Strip

BELIEFS_HEADING = "Believed (seen)"
ASSUMPTIONS_HEADING = "Assumed (told or guessed, not seen)"


class KnowledgePanel(ScrollView, can_focus=False):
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

    def _layout_lines(self) -> None:
        """Lay the text out as (component class, text) lines, blank between the parts."""
        lines = [("knowledge--heading", BELIEFS_HEADING)]
        lines += _listing("●", self.beliefs, "knowledge--belief", "nothing yet")
        lines += [("", ""), ("knowledge--heading", ASSUMPTIONS_HEADING)]
        lines += _listing("?", self.assumptions, "knowledge--assumption", "nothing")
        self._lines = lines
        width = max(len(text) for _, text in lines)
        self.virtual_size = Size(width, len(lines))

    def render_line(self, y: int) -> Strip:
        scroll_x, scroll_y = self.scroll_offset
        index = scroll_y + y
        width = self.scrollable_content_region.width
        if index >= len(self._lines):
            return Strip.blank(width, self.rich_style)
        component, text = self._lines[index]
        style = self.rich_style
        if component:
            style += self.get_component_rich_style(component)
        strip = Strip([Segment(text, style)], len(text))
        return strip.crop_extend(scroll_x, scroll_x + width, self.rich_style)


def _listing(
    glyph: str, items: tuple[str, ...], component: str, empty: str
) -> list[tuple[str, str]]:
    if not items:
        return [("knowledge--empty", empty)]
    return [(component, f"{glyph} {item}") for item in items]
