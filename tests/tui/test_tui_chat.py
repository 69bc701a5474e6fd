"""Pilot tests: the conversation with a scripted backend."""

from __future__ import annotations

from textual.pilot import Pilot
from tui_helpers import lines_from, wait_until
from tui_scripted_backend import CUP_CHOICES, CUP_QUESTION, ScriptedBackend

from chatbot.app import SemplanApp
from chatbot.session import StepState
from chatbot.tui.choices import ChoiceBar, ChoiceButton
from chatbot.tui.conversation import Speaker
from chatbot.tui.plan_panel import PlanPanel

App = tuple[SemplanApp, Pilot[None]]


async def type_line(pilot: Pilot[None], text: str) -> None:
    await pilot.press(*text)
    await pilot.press("enter")


async def test_a_typed_command_is_shown_and_reaches_the_backend(
    started: App, backend: ScriptedBackend
) -> None:
    app, pilot = started
    await type_line(pilot, "go to the kitchen")
    await wait_until(pilot, lambda: backend.calls.submitted == ["go to the kitchen"])
    assert lines_from(app, Speaker.USER) == ["go to the kitchen"]


async def test_the_plan_panel_advances_to_done(started: App) -> None:
    app, pilot = started
    await type_line(pilot, "go to the kitchen")
    plan = app.query_one(PlanPanel)
    await wait_until(pilot, lambda: [s.status for s in plan.steps] == [StepState.DONE])
    await wait_until(pilot, lambda: "Done." in lines_from(app, Speaker.ROBOT))


async def test_a_question_shows_its_choices(started: App) -> None:
    app, pilot = started
    await type_line(pilot, "bring me a cup")
    bar = app.query_one(ChoiceBar)
    await wait_until(pilot, lambda: bar.choices == CUP_CHOICES)
    assert bar.display
    assert any(line.startswith(CUP_QUESTION) for line in lines_from(app, Speaker.ROBOT))


async def test_typing_a_choice_number_answers_with_that_choice(
    started: App, backend: ScriptedBackend
) -> None:
    app, pilot = started
    await type_line(pilot, "bring me a cup")
    await wait_until(pilot, lambda: app.query_one(ChoiceBar).choices == CUP_CHOICES)
    await type_line(pilot, "2")
    await wait_until(pilot, lambda: backend.calls.submitted[-1:] == ["the red cup"])
    assert not app.query_one(ChoiceBar).display


async def test_clicking_a_choice_answers_with_it(started: App, backend: ScriptedBackend) -> None:
    app, pilot = started
    await type_line(pilot, "bring me a cup")
    await wait_until(pilot, lambda: app.query_one(ChoiceBar).choices == CUP_CHOICES)
    await pilot.pause()
    assert await pilot.click(app.query(ChoiceButton).first())
    await wait_until(pilot, lambda: backend.calls.submitted[-1:] == ["the white cup"])


async def test_pressing_a_number_on_the_choices_answers_with_it(
    started: App, backend: ScriptedBackend
) -> None:
    app, pilot = started
    await type_line(pilot, "bring me a cup")
    await wait_until(pilot, lambda: app.query_one(ChoiceBar).choices == CUP_CHOICES)
    await pilot.pause()
    app.query(ChoiceButton).first().focus()
    await pilot.press("2")
    await wait_until(pilot, lambda: backend.calls.submitted[-1:] == ["the red cup"])
    assert app.focused is not None and app.focused.id == "input"


async def test_an_answered_question_runs_its_plan_to_the_end(started: App) -> None:
    app, pilot = started
    await type_line(pilot, "bring me a cup")
    await wait_until(pilot, lambda: app.query_one(ChoiceBar).choices == CUP_CHOICES)
    await type_line(pilot, "1")
    plan = app.query_one(PlanPanel)
    await wait_until(
        pilot, lambda: len(plan.steps) == 4 and all(s.status is StepState.DONE for s in plan.steps)
    )
    assert plan.steps[1].text == "pick up the white cup"


async def test_slash_stop_stops_a_running_task(started: App, backend: ScriptedBackend) -> None:
    app, pilot = started
    await type_line(pilot, "patrol")
    plan = app.query_one(PlanPanel)
    await wait_until(pilot, lambda: plan.steps[:1] and plan.steps[0].status is StepState.RUNNING)
    await type_line(pilot, "/stop")
    await wait_until(pilot, lambda: plan.steps[0].status is StepState.FAILED)
    assert backend.calls.stops == 1
    await wait_until(pilot, lambda: "Stopped, as you asked." in lines_from(app, Speaker.ROBOT))


async def test_escape_stops_the_task(started: App, backend: ScriptedBackend) -> None:
    _, pilot = started
    await pilot.press("escape")
    assert backend.calls.stops == 1


async def test_a_new_question_replaces_the_choices_shown(started: App) -> None:
    app, pilot = started
    bar = app.query_one(ChoiceBar)
    bar.offer(("a", "b"))
    bar.offer(("c", "d"))
    await pilot.pause()
    assert [button.number for button in bar.query(ChoiceButton)] == [1, 2]
    assert bar.choices == ("c", "d")
