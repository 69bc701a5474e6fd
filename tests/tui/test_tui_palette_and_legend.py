"""The command palette has the session's commands; the plan panel says what its marks mean."""

from __future__ import annotations

from textual.pilot import Pilot
from tui_helpers import lines_from

from chatbot.app import SemplanApp
from chatbot.session import PlanShown, StepState, StepStateChanged, StepView
from chatbot.tui.chat_input import ChatInput
from chatbot.tui.conversation import Speaker
from chatbot.tui.plan_panel import PlanPanel

App = tuple[SemplanApp, Pilot[None]]


def palette(app: SemplanApp) -> dict[str, object]:
    return {command.title: command.callback for command in app.get_system_commands(app.screen)}


async def test_the_palette_offers_save_world_reset_and_theme(started: App) -> None:
    app, _ = started
    titles = set(palette(app))
    assert {"Save the conversation", "Load another world", "Reset", "Theme"} <= titles


async def test_save_from_the_palette_leaves_the_command_to_finish_in_the_input(
    started: App,
) -> None:
    app, pilot = started
    save = palette(app)["Save the conversation"]
    assert callable(save)
    save()
    await pilot.pause()
    chat_input = app.query_one(ChatInput)
    assert chat_input.value == "/save " and app.focused is chat_input


async def test_a_replaced_step_is_explained_under_the_plan(started: App) -> None:
    app, pilot = started
    steps = (StepView(0, "go to the kitchen"), StepView(1, "look on the table"))
    app.apply_event(PlanShown(steps))
    await pilot.pause()
    panel = app.query_one(PlanPanel)
    shown = [panel.line_at(i) for i in range(20)]
    assert not any(line and "↺" in line[1] for line in shown)
    app.apply_event(StepStateChanged(1, StepState.REPLACED))
    await pilot.pause()
    texts = " ".join(line[1] for i in range(20) if (line := panel.line_at(i)))
    assert "↺ dropped: a new plan took over" in texts


async def test_help_says_what_the_plan_marks_mean(started: App) -> None:
    app, pilot = started
    await pilot.press("f1")
    assert "↺ dropped: a new plan took over" in lines_from(app, Speaker.NOTE)[-1]
