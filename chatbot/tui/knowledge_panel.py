"""The knowledge panel: what the robot believes (saw) apart from what it only assumes."""

from __future__ import annotations

from textual.app import ComposeResult
from textual.containers import VerticalScroll
from textual.content import Content
from textual.widgets import Static


def _listing(glyph: str, lines: tuple[str, ...], empty: str) -> Content:
    return Content("\n".join(f"{glyph} {line}" for line in lines) if lines else empty)


class KnowledgePanel(VerticalScroll, can_focus=False):
    """Beliefs first, then assumptions, each under its own heading and style."""

    BORDER_TITLE = "Knowledge"

    def __init__(self, *, id: str | None = None, classes: str | None = None) -> None:
        super().__init__(id=id, classes=classes)
        self.beliefs: tuple[str, ...] = ()
        self.assumptions: tuple[str, ...] = ()

    def compose(self) -> ComposeResult:
        yield Static("Believed (seen)", classes="heading")
        yield Static(_listing("●", (), "nothing yet"), id="beliefs", classes="beliefs")
        yield Static("Assumed (told or guessed, not seen)", classes="heading")
        yield Static(_listing("?", (), "nothing"), id="assumptions", classes="assumptions")

    def show(self, beliefs: tuple[str, ...], assumptions: tuple[str, ...]) -> None:
        self.beliefs, self.assumptions = beliefs, assumptions
        self.query_one("#beliefs", Static).update(_listing("●", beliefs, "nothing yet"))
        self.query_one("#assumptions", Static).update(_listing("?", assumptions, "nothing"))
