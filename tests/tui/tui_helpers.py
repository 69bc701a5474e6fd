"""Helpers for the Pilot tests: waiting for the app, reading the screen as text."""

from __future__ import annotations

import io
import os
import time
from collections.abc import Callable
from pathlib import Path

from rich.console import Console
from textual.css.query import NoMatches
from textual.pilot import Pilot

from chatbot.app import SemplanApp
from chatbot.tui.conversation import Conversation, Speaker

SIZE = (100, 30)
SNAPSHOTS = Path(__file__).parent / "snapshots"
WAIT_S = 5.0


async def wait_until(pilot: Pilot[None], condition: Callable[[], bool]) -> None:
    """Let the app run until ``condition`` holds; fail after WAIT_S."""
    deadline = time.monotonic() + WAIT_S
    while not _holds(condition):
        if time.monotonic() > deadline:
            raise AssertionError("the app did not get there in time")
        await pilot.pause(0.01)


def _holds(condition: Callable[[], bool]) -> bool:
    """Return the condition; a widget not mounted yet (a slow start) is not there yet."""
    try:
        return condition()
    except NoMatches:
        return False


def lines_from(app: SemplanApp, speaker: Speaker) -> list[str]:
    return [text for who, text in app.query_one(Conversation).entries() if who is speaker]


def screen_text(app: SemplanApp) -> str:
    """Return the screen as plain text, one line per terminal row (no colours)."""
    width, height = app.size
    console = Console(width=width, height=height, file=io.StringIO(), record=True)
    # export_screenshot renders the same way, to SVG; text is what the layout tests need.
    console.print(app.screen._compositor.render_update(full=True))
    return "\n".join(line.rstrip() for line in console.export_text().splitlines())


def matches_snapshot(app: SemplanApp, name: str) -> bool:
    text = screen_text(app) + "\n"
    path = SNAPSHOTS / f"{name}.txt"
    if os.environ.get("SEMPLAN_UPDATE_SNAPSHOTS") == "1":
        SNAPSHOTS.mkdir(exist_ok=True)
        path.write_text(text, encoding="utf-8")
    expected = path.read_text(encoding="utf-8") if path.exists() else ""
    return text == expected
