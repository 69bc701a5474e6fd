"""80x24 first: everything fits, nothing scrolls sideways, and a snapshot at that size."""

from __future__ import annotations

from collections.abc import AsyncIterator

import pytest
from textual.pilot import Pilot
from textual.widgets import Footer
from tui_helpers import matches_snapshot, screen_text, wait_until
from tui_scripted_backend import ScriptedBackend

from chatbot.app import SemplanApp, make_app
from chatbot.session import KnowledgeShown, RobotSaid, RobotStatus
from chatbot.tui.choices import ChoiceBar, ChoiceButton
from chatbot.tui.conversation import Conversation, Speaker
from chatbot.tui.knowledge_panel import KnowledgePanel
from chatbot.tui.status_line import StatusLine

SMALL = (80, 24)
App = tuple[SemplanApp, Pilot[None]]
LONG_CHOICES = ("the big blue mug on the table", "the small red cup", "the white cup by the sink")


@pytest.fixture
async def small() -> AsyncIterator[App]:
    backend = ScriptedBackend()
    app = make_app(backend)
    async with app.run_test(size=SMALL) as pilot:
        await wait_until(pilot, backend.started.is_set)
        await pilot.pause()
        yield app, pilot


async def test_the_conversation_keeps_most_of_an_80_column_screen(small: App) -> None:
    app, _ = small
    assert app.query_one(Conversation).region.width >= 48


async def test_three_long_choices_stack_inside_the_screen(small: App) -> None:
    app, pilot = small
    app.apply_event(RobotSaid("Which one?", LONG_CHOICES))
    await pilot.pause(0.1)
    buttons = list(app.query(ChoiceButton))
    assert len(buttons) == 3 and app.query_one(ChoiceBar).has_class("-stacked")
    assert all(b.region.right <= SMALL[0] and b.region.width > 0 for b in buttons)


async def test_the_knowledge_panel_wraps_instead_of_scrolling_sideways(small: App) -> None:
    app, pilot = small
    long_fact = "the tall green plant with the broad leaves is in the corner of the living room"
    app.apply_event(KnowledgeShown((long_fact,), ()))
    await pilot.pause()
    panel = app.query_one(KnowledgePanel)
    assert panel.virtual_size.width <= panel.scrollable_content_region.width
    assert "broad leaves" in screen_text(app).replace("\n", " ") or "broad" in screen_text(app)


async def test_a_long_status_is_cut_to_one_row_with_the_loading_part_kept(small: App) -> None:
    app, pilot = small
    app.apply_event(RobotStatus("desk (study)", ("a coke",), "give the coke to Jamie " * 3))
    app.query_one(StatusLine).show_busy("building the house")
    await pilot.pause()
    row = screen_text(app).splitlines()[SMALL[1] - 2]
    assert "building the house" in row and len(row) <= SMALL[0]


async def test_the_footer_shows_the_keys_within_80_columns(small: App) -> None:
    app, _ = small
    footer = screen_text(app).splitlines()[app.query_one(Footer).region.y]
    for key in ("Scroll", "Pane", "Quit", "Help", "Knowledge"):
        assert key in footer


async def test_the_80x24_first_screen_matches_its_snapshot(small: App) -> None:
    app, _ = small
    assert matches_snapshot(app, "first_screen_80x24")


async def test_an_80x24_question_matches_its_snapshot(small: App) -> None:
    app, pilot = small
    app.apply_event(RobotSaid("Which one?", LONG_CHOICES))
    await pilot.pause(0.1)
    assert matches_snapshot(app, "question_80x24")


async def test_the_newest_line_stays_in_sight_when_the_screen_shrinks() -> None:
    backend = ScriptedBackend()
    app = make_app(backend)
    async with app.run_test(size=(160, 48)) as pilot:
        await wait_until(pilot, backend.started.is_set)
        conversation = app.query_one(Conversation)
        for n in range(60):
            conversation.add(Speaker.ROBOT, f"report number {n}, a line that wraps at 80")
        await pilot.pause()
        await pilot.resize_terminal(*SMALL)
        await pilot.pause()
        assert "report number 59" in screen_text(app)
        assert conversation.scroll_offset.y == conversation.max_scroll_y
