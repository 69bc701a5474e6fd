"""A chat recorded to a file tells the whole story: both sides of it, across a /reset,
from a command typed while the chat was still loading (before the recording opened)."""

from __future__ import annotations

import threading
import time
from pathlib import Path

import pyarrow as pa
import pytest
from telemetry_rrd import Chunks, column, read_rrd

from chatbot.backend import SimBackend
from chatbot.session import RerunMode, RerunTarget, RobotSaid, SessionEvent, TaskEnded
from chatbot.telemetry import paths

WAIT_S = 120.0


class Said:
    """The robot's lines as the chat would show them, waited on from the test."""

    def __init__(self) -> None:
        self.lines: list[str] = []
        self._changed = threading.Condition()

    def __call__(self, event: SessionEvent) -> None:
        if isinstance(event, (RobotSaid, TaskEnded)):
            with self._changed:
                self.lines.append(event.text)
                self._changed.notify_all()

    def wait_for(self, words: str, times: int = 1) -> None:
        """Wait until the robot has said ``words`` (in a line) ``times`` times in all."""
        with self._changed:
            found = self._changed.wait_for(
                lambda: sum(words in line for line in self.lines) >= times, timeout=WAIT_S
            )
        assert found, f"the robot never said {words!r} {times} times: {self.lines}"


@pytest.fixture(scope="module")
def recording(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("chat")
    with pytest.MonkeyPatch.context() as patch:  # rerun's analytics out of the home
        for variable in ("XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME"):
            (folder / variable).mkdir()
            patch.setenv(variable, str(folder / variable))
        path = folder / "chat.rrd"
        backend = SimBackend(
            world_path=None,
            kb_path=folder / "kb.sqlite",
            rerun=RerunTarget(RerunMode.SAVE, path),
        )
        said = Said()
        backend.start(said)
        try:
            # typed at once, as the chat loads: the recording opens after its answer
            backend.submit("go to the kitchen")
            said.wait_for("I'm ready")
            said.wait_for("Done")
            backend.reset()
            said.wait_for("I start afresh")
            backend.submit("go to the kitchen")
            said.wait_for("Done", times=2)
            time.sleep(0.2)
        finally:
            backend.shutdown(30.0)
    return path


@pytest.fixture(scope="module")
def chat(recording: Path) -> Chunks:
    return read_rrd(recording)


def test_both_sides_of_the_chat_are_in_the_recording(chat: Chunks) -> None:
    person = column(chat["/" + paths.PERSON_LINES], "TextLog:text")
    robot = [t for (t,) in column(chat["/" + paths.ROBOT_LINES], "TextLog:text")]
    assert person == [["go to the kitchen"], ["/reset"], ["go to the kitchen"]]
    assert any("I'm ready" in t for t in robot) and any("afresh" in t for t in robot)


def test_the_second_task_comes_after_the_first_on_every_timeline(chat: Chunks) -> None:
    plans = chat["/" + paths.PLAN]  # a plan per task, and one per replan
    tasks = column(plans, paths.TIMELINE_TASK)
    assert tasks[0] == 1 and tasks[-1] == 2 and tasks == sorted(tasks)
    for timeline in (paths.TIMELINE_SIM, paths.TIMELINE_STEP):
        values = column(plans, timeline)
        first_task_last = max(v for v, task in zip(values, tasks, strict=True) if task == 1)
        assert first_task_last < values[-1], timeline


def test_the_robot_never_goes_back_in_time_after_the_reset(chat: Chunks) -> None:
    batches: list[pa.RecordBatch] = chat["/" + paths.ROBOT]
    times = column(batches, paths.TIMELINE_SIM)
    assert times == sorted(times) and len(set(times)) == len(times)


def test_every_view_of_the_layout_shows_something_the_chat_recorded(
    chat: Chunks, recording: Path
) -> None:
    blueprint = read_rrd(recording, blueprint=True)
    origins = [
        column(batches, "ViewBlueprint:space_origin")[-1][0]
        for batches in blueprint.values()
        if column(batches, "ViewBlueprint:space_origin")
    ]
    assert len(origins) >= 8
    for origin in origins:
        assert any(e == origin or e.startswith(origin.rstrip("/") + "/") for e in chat), origin
