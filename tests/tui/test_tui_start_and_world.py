"""Starting the chat and changing its world: a bad file is told at once and loses nothing."""

from __future__ import annotations

import threading
from pathlib import Path

import pytest
from textual.pilot import Pilot
from tui_helpers import SIZE, lines_from, wait_until
from tui_scripted_backend import ScriptedBackend

from chatbot.app import SemplanApp, make_app
from chatbot.backend import SimBackend
from chatbot.cli import main
from chatbot.session import (
    BackendError,
    Busy,
    Emit,
    RerunMode,
    RerunTarget,
    RobotStatus,
    SessionEvent,
    TaskEnded,
)
from chatbot.tui.conversation import Conversation, Speaker
from chatbot.tui.status_line import StatusLine
from kb.world import default_world_path, load_world
from sim.robot import SimRobot

App = tuple[SemplanApp, Pilot[None]]
BAD_YAML = "name: bad\nrooms: [\n"
PLANNING_ALONE = """\
name: flat
speaker: ann
house:
  rooms: [{id: hall}]
  furniture: [{id: shelf, type: shelf, room: hall}]
knowledge:
  robot: {room: hall, near: shelf}
  people: [{id: ann, name: Ann, gender: female, near: shelf}]
"""


def bad_world(tmp_path: Path) -> Path:
    path = tmp_path / "bad.yaml"
    path.write_text(BAD_YAML)
    return path


def test_a_bad_world_at_start_exits_2_naming_the_file_and_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = bad_world(tmp_path)
    assert main(["chat", "--world", str(path), "--rerun", "off"]) == 2
    assert f"{path}:3:" in capsys.readouterr().err


def test_a_bad_world_file_later_keeps_the_session_and_says_why(tmp_path: Path) -> None:
    backend = SimBackend(
        world_path=None, kb_path=tmp_path / "kb.sqlite", rerun=RerunTarget(RerunMode.OFF)
    )
    heard: list[SessionEvent] = []
    backend._emit = heard.append
    running = object()
    backend._session = running  # type: ignore[assignment]
    backend._rebuild(bad_world(tmp_path), forget=True)
    assert backend._session is running
    assert backend.world_path == default_world_path()
    errors = [e.text for e in heard if isinstance(e, BackendError)]
    assert len(errors) == 1 and "bad.yaml:3:" in errors[0] and "kept the house" in errors[0]


def test_the_simulator_child_prints_into_its_log_not_the_terminal(
    tmp_path: Path, capfd: pytest.CaptureFixture[str]
) -> None:
    log = tmp_path / "sim.log"
    with SimRobot(load_world(default_world_path()), output=log):
        pass
    printed = capfd.readouterr()
    assert "pybullet" not in printed.out + printed.err
    assert "pybullet build time" in log.read_text()


async def test_the_status_says_idle_once_the_task_ended(started: App) -> None:
    app, pilot = started
    app.apply_event(RobotStatus("study", (), "go to the kitchen"))
    app.apply_event(TaskEnded(True, "Done."))
    await pilot.pause()
    status = app.query_one(StatusLine)
    assert status.robot is not None and status.robot.step is None
    assert "step: idle" in str(status.render())
    assert "Done." in lines_from(app, Speaker.ROBOT)


def crowded_world(tmp_path: Path) -> Path:
    """The default house with more bowls on the nightstand than fit: it reads, but the
    simulator cannot build it."""
    text = default_world_path().read_text()
    bowls = "".join(
        f"    - {{id: extra_bowl{n}, type: bowl, on: nightstand, colour: blue, size: big}}\n"
        for n in range(40)
    )
    marker = "  objects:\n    # kitchen table"
    assert marker in text
    path = tmp_path / "crowded.yaml"
    path.write_text(text.replace(marker, "  objects:\n" + bowls + "    # kitchen table", 1))
    return path


class NoParser:
    """Stands in for the parser's child process: this test parses nothing."""

    def wait_loaded(self) -> None:
        pass

    def close(self) -> None:
        pass


def test_a_house_that_cannot_be_built_is_said_and_another_world_then_loads(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import chatbot.backend

    monkeypatch.setattr(chatbot.backend, "start_parser", lambda models, output: NoParser())
    backend = SimBackend(
        world_path=crowded_world(tmp_path),
        kb_path=tmp_path / "kb.sqlite",
        rerun=RerunTarget(RerunMode.OFF),
        sim_output=tmp_path / "sim.log",
    )
    heard: list[SessionEvent] = []
    news = threading.Condition()

    def emit(event: SessionEvent) -> None:
        with news:
            heard.append(event)
            news.notify_all()

    def said(text: str) -> bool:
        return any(text in getattr(e, "text", "") for e in heard)

    backend.start(emit)
    try:
        with news:
            assert news.wait_for(lambda: said("I could not start"), 60), heard
        busy = [e for e in heard if isinstance(e, Busy)]
        assert busy and not busy[-1].is_busy  # nothing left spinning
        assert said("/world FILE")
        backend.submit("go to the kitchen")
        with news:
            assert news.wait_for(lambda: said("I have no house to work in"), 60), heard
        assert not said("Something went wrong")  # what to do next, not a fault
        backend.load_world(default_world_path())
        with news:
            assert news.wait_for(lambda: said("I start afresh in default house"), 60), heard
        assert backend._session is not None
    finally:
        backend.shutdown(10.0)


async def test_a_line_typed_while_loading_is_told_it_will_be_answered_once() -> None:
    backend = ScriptedBackend(hold=True)
    app = make_app(backend)
    async with app.run_test(size=SIZE) as pilot:
        await wait_until(pilot, lambda: bool(app.query_one(StatusLine).busy))
        for line in ("go to the kitchen", "and then the study"):
            await pilot.press(*line, "enter")
        notes = [n for n in lines_from(app, Speaker.NOTE) if "will answer as soon as" in n]
        assert notes == [
            "The robot is still loading language models; it will answer as soon as it can."
        ]
        backend.finish_loading.set()
        await wait_until(pilot, backend.started.is_set)


async def test_three_things_loading_are_said_as_one_list() -> None:
    backend = ScriptedBackend(hold=True)
    app = make_app(backend)
    async with app.run_test(size=SIZE) as pilot:
        await wait_until(pilot, lambda: bool(app.query_one(StatusLine).busy))
        await wait_until(pilot, lambda: app.query_one(Conversation) is not None)
        for what in ("loading the planner", "building the house"):
            app.apply_event(Busy(True, what))
        await pilot.press(*"go to the kitchen", "enter")
        notes = [n for n in lines_from(app, Speaker.NOTE) if "will answer as soon as" in n]
        assert notes == [
            "The robot is still loading language models, loading the planner and building"
            " the house; it will answer as soon as it can."
        ]
        backend.finish_loading.set()


def no_chat(monkeypatch: pytest.MonkeyPatch) -> None:
    """A world let through would start no backend and no screen here: main returns 0."""
    import chatbot.commands.chat as chat_command

    monkeypatch.setattr(chat_command, "load_backend_factory", lambda: lambda options: None)
    monkeypatch.setattr(chat_command, "run_app", lambda backend, rerun: 0)


def test_a_house_the_simulator_cannot_build_at_start_exits_2_naming_the_file(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    no_chat(monkeypatch)
    path = crowded_world(tmp_path)
    assert main(["chat", "--world", str(path), "--rerun", "off"]) == 2
    err = capsys.readouterr().err
    assert f"{path}: the simulator cannot build this house" in err and "surface is full" in err


def test_a_world_for_planning_alone_at_start_exits_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    no_chat(monkeypatch)
    path = tmp_path / "plan_only.yaml"
    path.write_text(PLANNING_ALONE)
    assert main(["chat", "--world", str(path), "--rerun", "off"]) == 2
    assert f"{path}: this world is for planning alone" in capsys.readouterr().err


class BrokenParser(NoParser):
    """A parser's child that could not load its models."""

    def wait_loaded(self) -> None:
        raise RuntimeError("stanza models missing in /nowhere")


def test_a_start_another_world_cannot_mend_does_not_offer_one(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import chatbot.backend

    monkeypatch.setattr(chatbot.backend, "start_parser", lambda models, output: BrokenParser())
    backend = SimBackend(
        world_path=None,
        kb_path=tmp_path / "kb.sqlite",
        rerun=RerunTarget(RerunMode.OFF),
        sim_output=tmp_path / "sim.log",
    )
    heard: list[str] = []
    news = threading.Condition()

    def emit(event: SessionEvent) -> None:
        with news:
            heard.append(getattr(event, "text", ""))
            news.notify_all()

    def told() -> list[str]:
        return [text for text in heard if "could not start" in text]

    backend.start(emit)
    try:
        backend.submit("go to the kitchen")  # answered after the start failed
        with news:
            assert news.wait_for(lambda: len(told()) == 2, 60), heard
    finally:
        backend.shutdown(10.0)
    assert all("models missing" in t and "/quit" in t and "/world" not in t for t in told())


class SaysNothing(ScriptedBackend):
    """A backend whose start the test plays out itself."""

    def start(self, emit: Emit) -> None:
        pass


async def test_a_start_that_failed_is_said_on_the_status_line_not_starting_forever() -> None:
    app = make_app(SaysNothing())
    async with app.run_test(size=SIZE) as pilot:
        await pilot.pause()
        for event in (
            Busy(True, "loading the language models"),
            BackendError("I could not start: the models are missing."),
            Busy(False, "loading the language models"),
        ):
            app.apply_event(event)
        await pilot.pause()
        status = app.query_one(StatusLine)
        assert "not started" in str(status.render())
        app.apply_event(RobotStatus("near the desk (the study)", ()))  # another world loaded
        await pilot.pause()
        assert "near the desk" in str(status.render())
