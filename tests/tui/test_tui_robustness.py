"""Pilot tests: odd input, failing backends and quitting never kill the session."""

from __future__ import annotations

import threading
from pathlib import Path

from textual import events
from textual.pilot import Pilot
from tui_helpers import SIZE, lines_from, wait_until
from tui_scripted_backend import ScriptedBackend

from chatbot.app import SemplanApp, make_app
from chatbot.session import StepState
from chatbot.slash import EMPTY_REPLY, MAX_INPUT_CHARS
from chatbot.tui.chat_input import ChatInput
from chatbot.tui.conversation import Speaker
from chatbot.tui.plan_panel import PlanPanel

App = tuple[SemplanApp, Pilot[None]]


async def type_line(pilot: Pilot[None], text: str) -> None:
    await pilot.press(*text)
    await pilot.press("enter")


async def paste_and_send(app: SemplanApp, pilot: Pilot[None], text: str) -> None:
    app.query_one(ChatInput).post_message(events.Paste(text))
    await pilot.pause()
    await pilot.press("enter")


async def test_an_empty_line_gets_a_gentle_reply(started: App, backend: ScriptedBackend) -> None:
    app, pilot = started
    await pilot.press("enter")
    assert lines_from(app, Speaker.NOTE)[-1] == EMPTY_REPLY
    assert backend.calls.submitted == []


async def test_a_huge_paste_is_cut_with_a_note(started: App, backend: ScriptedBackend) -> None:
    app, pilot = started
    await paste_and_send(app, pilot, "please " * 3000)
    await wait_until(pilot, lambda: len(backend.calls.submitted) == 1)
    assert len(backend.calls.submitted[0]) <= MAX_INPUT_CHARS
    assert "I kept the first" in lines_from(app, Speaker.NOTE)[-1]


async def test_control_characters_in_a_paste_are_stripped(
    started: App, backend: ScriptedBackend
) -> None:
    app, pilot = started
    await paste_and_send(app, pilot, "\x1b[31mgo to\nthe kitchen\x07\x00")
    await wait_until(pilot, lambda: backend.calls.submitted == ["go to the kitchen"])


async def test_a_failing_job_in_the_worker_is_a_robot_message_and_the_session_goes_on(
    started: App, backend: ScriptedBackend
) -> None:
    app, pilot = started
    await type_line(pilot, "explode")
    await wait_until(pilot, lambda: bool(lines_from(app, Speaker.ERROR)))
    assert "the planner fell over" in lines_from(app, Speaker.ERROR)[0]
    await type_line(pilot, "go to the kitchen")
    plan = app.query_one(PlanPanel)
    await wait_until(pilot, lambda: [s.status for s in plan.steps] == [StepState.DONE])


class RaisingBackend(ScriptedBackend):
    def save_transcript(self, path: Path) -> None:
        raise PermissionError(f"cannot write {path}")


async def test_a_backend_method_that_raises_is_shown_and_the_app_goes_on(tmp_path: Path) -> None:
    backend = RaisingBackend()
    app = make_app(backend)
    async with app.run_test(size=SIZE) as pilot:
        await wait_until(pilot, backend.started.is_set)
        await type_line(pilot, "/save x.yaml")
        assert lines_from(app, Speaker.ERROR) == ["Could not save x.yaml: cannot write x.yaml"]
        await type_line(pilot, "go to the kitchen")
        await wait_until(pilot, lambda: "Done." in lines_from(app, Speaker.ROBOT))


async def test_events_emitted_from_another_thread_reach_the_screen(started: App) -> None:
    app, pilot = started
    from chatbot.session import RobotSaid

    sender = threading.Thread(target=app.bridge.emit, args=(RobotSaid("hello from afar"),))
    sender.start()
    sender.join()
    await wait_until(pilot, lambda: "hello from afar" in lines_from(app, Speaker.ROBOT))


async def test_quitting_mid_task_stops_the_robot_and_closes_the_worker(
    started: App, backend: ScriptedBackend
) -> None:
    app, pilot = started
    await type_line(pilot, "patrol")
    plan = app.query_one(PlanPanel)
    await wait_until(pilot, lambda: bool(plan.steps) and plan.steps[0].status is StepState.RUNNING)
    await pilot.press("ctrl+q")
    await wait_until(pilot, lambda: app.return_code is not None)
    assert backend.calls.shutdowns == [app.shutdown_timeout_s]
    assert backend.closed_cleanly is True


async def test_the_backend_is_shut_down_once_however_the_app_ends(backend: ScriptedBackend) -> None:
    app = make_app(backend)
    async with app.run_test(size=SIZE) as pilot:
        await wait_until(pilot, backend.started.is_set)
        await pilot.press("ctrl+q")
        await wait_until(pilot, lambda: app.return_code is not None)
    app.shutdown_backend()
    assert len(backend.calls.shutdowns) == 1


class HangingBackend(ScriptedBackend):
    def shutdown(self, timeout_s: float) -> None:
        self.calls.shutdowns.append(timeout_s)
        threading.Event().wait(30.0)  # ignores its timeout


async def test_a_backend_that_hangs_on_shutdown_does_not_keep_the_app_open() -> None:
    backend = HangingBackend()
    app = make_app(backend, shutdown_timeout_s=0.05)
    async with app.run_test(size=SIZE) as pilot:
        await wait_until(pilot, backend.started.is_set)
        await pilot.press("ctrl+q")
        await wait_until(pilot, lambda: app.return_code is not None)
    assert app.shutdown_clean is False
