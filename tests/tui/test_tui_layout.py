"""The layout at a fixed terminal size: where each part is, and text snapshots of screens.

The snapshots are the screen as plain text (no colours) in tests/tui/snapshots/. After a
deliberate change of layout, rewrite them with SEMPLAN_UPDATE_SNAPSHOTS=1 and review the
diff like code.
"""

from __future__ import annotations

from pathlib import Path

from textual.pilot import Pilot
from textual.widgets import Footer
from tui_helpers import SIZE, matches_snapshot, screen_text, wait_until
from tui_scripted_backend import CUP_CHOICES

from chatbot.app import SemplanApp
from chatbot.session import StepState
from chatbot.tui.chat_input import ChatInput
from chatbot.tui.choices import ChoiceBar
from chatbot.tui.conversation import Conversation
from chatbot.tui.knowledge_panel import KnowledgePanel
from chatbot.tui.plan_panel import PlanPanel
from chatbot.tui.status_line import StatusLine

App = tuple[SemplanApp, Pilot[None]]
SNAPSHOTS = Path(__file__).parent / "snapshots"


async def type_line(pilot: Pilot[None], text: str) -> None:
    await pilot.press(*text)
    await pilot.press("enter")


async def test_the_panels_sit_right_of_the_conversation(started: App) -> None:
    app, _ = started
    conversation = app.query_one(Conversation).region
    plan, knowledge = app.query_one(PlanPanel).region, app.query_one(KnowledgePanel).region
    assert conversation.right <= plan.x
    assert plan.x == knowledge.x
    assert plan.bottom <= knowledge.y


async def test_the_status_line_and_footer_are_the_last_two_rows(started: App) -> None:
    app, _ = started
    width, height = SIZE
    assert app.query_one(StatusLine).region.y == height - 2
    assert app.query_one(Footer).region.y == height - 1
    assert app.query_one(StatusLine).region.width == width


async def test_the_input_is_under_the_conversation(started: App) -> None:
    app, _ = started
    assert app.query_one(Conversation).region.bottom <= app.query_one(ChatInput).region.y


async def test_the_first_screen_matches_its_snapshot(started: App) -> None:
    app, _ = started
    assert matches_snapshot(app, "first_screen")


async def test_a_question_with_choices_matches_its_snapshot(started: App) -> None:
    app, pilot = started
    await type_line(pilot, "bring me a cup")
    await wait_until(pilot, lambda: app.query_one(ChoiceBar).choices == CUP_CHOICES)
    await pilot.pause()
    assert matches_snapshot(app, "question")


async def test_a_plan_under_way_matches_its_snapshot(started: App) -> None:
    app, pilot = started
    await type_line(pilot, "patrol")
    plan = app.query_one(PlanPanel)
    await wait_until(pilot, lambda: bool(plan.steps) and plan.steps[0].status is StepState.RUNNING)
    await pilot.pause()
    assert matches_snapshot(app, "plan_under_way")


async def test_hiding_the_panels_rewraps_the_conversation_to_the_new_width(started: App) -> None:
    app, pilot = started
    assert "coke" not in screen_text(app).splitlines()[0]
    await pilot.press("f2", "f3")
    await pilot.pause(0.2)
    assert "bring me a coke" in screen_text(app).splitlines()[0]
