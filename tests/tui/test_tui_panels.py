"""Pilot tests: the plan, knowledge and status panels, the bindings and the palette."""

from __future__ import annotations

import threading

from textual.containers import Vertical
from textual.pilot import Pilot
from tui_helpers import SIZE, lines_from, wait_until
from tui_scripted_backend import ASSUMPTIONS, BELIEFS, ScriptedBackend

from chatbot.app import SemplanApp, make_app
from chatbot.session import Busy, PlanShown, StepState, StepStateChanged, StepView
from chatbot.tui.chat_input import ChatInput
from chatbot.tui.conversation import Speaker
from chatbot.tui.knowledge_panel import KnowledgePanel
from chatbot.tui.plan_panel import PlanPanel
from chatbot.tui.status_line import StatusLine

App = tuple[SemplanApp, Pilot[None]]


async def type_line(pilot: Pilot[None], text: str) -> None:
    await pilot.press(*text)
    await pilot.press("enter")


def emit_from_thread(app: SemplanApp, *events: object) -> None:
    sender = threading.Thread(target=lambda: [app.bridge.emit(e) for e in events])  # type: ignore[arg-type]
    sender.start()
    sender.join()


async def test_f2_hides_and_shows_the_plan_panel(started: App) -> None:
    app, pilot = started
    plan = app.query_one(PlanPanel)
    await pilot.press("f2")
    assert not plan.display
    await pilot.press("f2")
    assert plan.display


async def test_hiding_both_panels_hides_the_side_column(started: App) -> None:
    app, pilot = started
    await pilot.press("f2", "f3")
    assert not app.query_one("#side", Vertical).display


async def test_the_knowledge_panel_shows_beliefs_apart_from_assumptions(started: App) -> None:
    app, _ = started
    panel = app.query_one(KnowledgePanel)
    assert (panel.beliefs, panel.assumptions) == (BELIEFS, ASSUMPTIONS)
    lines = {strip.text.rstrip(): strip for strip in map(panel.render_line, range(20))}
    belief, assumption = lines[f"● {BELIEFS[0]}"], lines[f"? {ASSUMPTIONS[0]}"]
    # told apart at a glance: assumptions in another colour, and in italics
    belief_style, assumption_style = list(belief)[0].style, list(assumption)[0].style
    assert belief_style is not None and assumption_style is not None
    assert assumption_style.italic and not belief_style.italic
    assert assumption_style.color != belief_style.color


async def test_the_knowledge_panel_renders_only_the_lines_in_sight(started: App) -> None:
    app, pilot = started
    panel = app.query_one(KnowledgePanel)
    many = tuple(f"cup{i} is on the table" for i in range(500))
    panel.show(many, ())
    await pilot.pause()
    assert panel.virtual_size.height == 500 + 4
    panel.scroll_to(y=400, animate=False)
    await pilot.pause()
    assert panel.render_line(0).text.startswith("● cup399")


async def test_the_status_line_shows_the_step_being_executed(started: App) -> None:
    app, pilot = started
    await type_line(pilot, "patrol")
    status = app.query_one(StatusLine)
    await wait_until(pilot, lambda: "step: go to the kitchen" in str(status.render()))
    assert "robot: study" in str(status.render())


async def test_a_busy_backend_is_said_on_the_status_line_until_it_is_done(started: App) -> None:
    app, pilot = started
    status = app.query_one(StatusLine)
    emit_from_thread(app, Busy(True, "loading language models"))
    await wait_until(pilot, lambda: "loading language models" in str(status.render()))
    emit_from_thread(app, Busy(False, "loading language models"))
    await wait_until(pilot, lambda: "loading" not in str(status.render()))


async def test_a_replaced_step_is_marked_as_replaced(started: App) -> None:
    app, pilot = started
    plan = app.query_one(PlanPanel)
    emit_from_thread(
        app,
        PlanShown((StepView(0, "go to the kitchen"), StepView(1, "pick up the coke"))),
        StepStateChanged(1, StepState.REPLACED),
    )
    await wait_until(pilot, lambda: len(plan.steps) == 2)
    await pilot.pause()
    assert plan.steps[1].status is StepState.REPLACED
    line = plan.render_line(1)
    assert line.text.startswith("↺ 2. pick up the coke")
    style = list(line)[0].style
    assert style is not None and style.strike


async def test_a_state_for_a_step_not_shown_changes_nothing(started: App) -> None:
    app, pilot = started
    emit_from_thread(app, StepStateChanged(7, StepState.DONE))
    await pilot.pause()
    assert app.query_one(PlanPanel).steps == ()


async def test_up_recalls_the_previous_line(started: App) -> None:
    app, pilot = started
    await type_line(pilot, "go to the kitchen")
    await pilot.press("up")
    assert app.query_one(ChatInput).value == "go to the kitchen"


async def test_f1_shows_the_help(started: App) -> None:
    app, pilot = started
    await pilot.press("f1")
    assert "/save FILE" in lines_from(app, Speaker.NOTE)[-1]


async def test_the_command_palette_can_stop_the_task(
    started: App, backend: ScriptedBackend
) -> None:
    _, pilot = started
    await pilot.press("ctrl+p")
    await pilot.press(*"Stop task")
    await pilot.pause(0.3)
    await pilot.press("enter")
    await wait_until(pilot, lambda: backend.calls.stops == 1)


async def test_the_chat_takes_lines_while_the_models_are_still_loading() -> None:
    backend = ScriptedBackend(hold=True)
    app = make_app(backend)
    async with app.run_test(size=SIZE) as pilot:
        status = app.query_one(StatusLine)
        await wait_until(pilot, lambda: "loading language models" in str(status.render()))
        await type_line(pilot, "go to the kitchen")
        assert lines_from(app, Speaker.USER) == ["go to the kitchen"]
        backend.finish_loading.set()
        plan = app.query_one(PlanPanel)
        await wait_until(pilot, lambda: [s.status for s in plan.steps] == [StepState.DONE])
        assert "loading" not in str(status.render())


async def test_a_long_step_wraps_onto_an_indented_line(started: App) -> None:
    app, pilot = started
    plan = app.query_one(PlanPanel)
    long = "look for the small red coke on the kitchen table next to the fridge"
    emit_from_thread(app, PlanShown((StepView(0, long), StepView(1, "go to Jamie"))))
    await wait_until(pilot, lambda: len(plan.steps) == 2)
    await pilot.pause()
    lines = [plan.render_line(y).text.rstrip() for y in range(4)]
    assert lines[0].startswith("· 1. look for")
    assert lines[1].startswith("     ") and lines[1].strip()
    assert any(line.startswith("· 2. go to Jamie") for line in lines)
