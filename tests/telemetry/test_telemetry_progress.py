"""Plan progress reads back from the recording: the current step and three counters."""

from __future__ import annotations

from pathlib import Path

import pytest
from telemetry_rrd import Chunks, column, read_rrd

from chatbot.telemetry import executive_listener, paths

MOVE = {
    "index": 0,
    "action": "moveTo",
    "args": ["cupboard", "kitchen"],
    "text": "go to the cupboard",
}
FIND = {"index": 1, "action": "findObj", "args": ["coke1", "cupboard"], "text": ""}
PLAN = [MOVE, FIND]
FIND_AGAIN = {**FIND, "index": 0}
"""The find as the first step of the plan made after a replan (indexes are per plan)."""


class FakeEvent:
    def __init__(self, data: dict[str, object]) -> None:
        self.data = data

    def to_json(self) -> dict[str, object]:
        return self.data


def record(path: Path, events: list[dict[str, object]]) -> Chunks:
    listener = executive_listener(f"save:{path}")
    for data in events:
        listener(FakeEvent(data))
    listener.close()
    return read_rrd(path)


A_TASK: list[dict[str, object]] = [
    {"event": "planned", "plan": PLAN},
    {"event": "step_started", "step": MOVE, "attempt": 1},
    {"event": "observed", "step": MOVE, "searched": []},
    {"event": "step_done", "step": MOVE},
    {"event": "step_started", "step": FIND, "attempt": 1},
    {"event": "observed", "step": FIND, "searched": ["cupboard"]},
    {"event": "replanned", "reason": "the coke is not there", "plan": [FIND_AGAIN]},
    {"event": "step_started", "step": FIND_AGAIN, "attempt": 2},
    {"event": "observed", "step": FIND_AGAIN, "searched": ["cupboard", "fridge"]},
    {"event": "step_done", "step": FIND_AGAIN},
    {"event": "goal_reached", "reason": "Jamie has the coke"},
]


@pytest.fixture
def task(tmp_path: Path) -> Chunks:
    return record(tmp_path / "task.rrd", A_TASK)


def scalars(chunks: Chunks, path: str) -> list[float]:
    return [row[0] for row in column(chunks["/" + path], "Scalars:scalars")]


def test_the_current_step_shows_each_step_then_how_the_task_ended(task: Chunks) -> None:
    texts = [row[0] for row in column(task["/" + paths.CURRENT_STEP], "TextDocument:text")]
    assert texts == [
        "step 1: go to the cupboard",
        "step 2: findObj(coke1, cupboard)",
        "step 1: findObj(coke1, cupboard) (attempt 2)",
        "done: Jamie has the coke",
    ]


def test_the_plan_is_in_words_numbered_from_one(task: Chunks) -> None:
    [first, replanned] = [row[0] for row in column(task["/" + paths.PLAN], "TextDocument:text")]
    assert first == "1. go to the cupboard\n2. findObj(coke1, cupboard)"
    assert replanned == "1. findObj(coke1, cupboard)"


def test_the_plan_as_atoms_is_an_entity_of_its_own(task: Chunks) -> None:
    [first, _] = [row[0] for row in column(task["/" + paths.PLAN_ATOMS], "TextDocument:text")]
    assert first == "1. moveTo(cupboard, kitchen)\n2. findObj(coke1, cupboard)"


def test_steps_done_count_up_from_zero(task: Chunks) -> None:
    assert scalars(task, paths.STEPS_DONE) == [0.0, 1.0, 2.0]


def test_replans_count_each_new_plan_after_the_first(task: Chunks) -> None:
    assert scalars(task, paths.REPLANS) == [0.0, 1.0]


def test_places_searched_count_each_place_once(task: Chunks) -> None:
    assert scalars(task, paths.SEARCHED) == [0.0, 1.0, 2.0]


def test_counters_are_on_the_step_timeline(task: Chunks) -> None:
    # three steps started: the move, the find, and the find again after the replan
    assert column(task["/" + paths.STEPS_DONE], paths.TIMELINE_STEP) == [0, 1, 3]


def test_a_second_task_goes_on_along_the_step_and_task_timelines(tmp_path: Path) -> None:
    chunks = record(tmp_path / "two.rrd", A_TASK + A_TASK)
    assert column(chunks["/" + paths.STEPS_DONE], paths.TIMELINE_STEP) == [0, 1, 3, 3, 4, 6]
    assert column(chunks["/" + paths.STEPS_DONE], paths.TIMELINE_TASK) == [1, 1, 1, 2, 2, 2]


def test_a_new_task_starts_its_counters_at_zero(tmp_path: Path) -> None:
    second = [{"event": "planned", "plan": PLAN}]
    chunks = record(tmp_path / "two.rrd", A_TASK + second)
    assert scalars(chunks, paths.REPLANS) == [0.0, 1.0, 0.0]


def test_a_failed_goal_shows_its_reason_as_the_current_step(tmp_path: Path) -> None:
    events = [{"event": "planned", "plan": PLAN}, {"event": "goal_failed", "reason": "no coke"}]
    chunks = record(tmp_path / "failed.rrd", events)
    texts = [row[0] for row in column(chunks["/" + paths.CURRENT_STEP], "TextDocument:text")]
    assert texts == ["failed: no coke"]


def test_a_reason_that_already_says_done_is_not_prefixed_twice(tmp_path: Path) -> None:
    events = [{"event": "planned", "plan": PLAN}, {"event": "goal_reached", "reason": "done: ok"}]
    chunks = record(tmp_path / "done.rrd", events)
    texts = [row[0] for row in column(chunks["/" + paths.CURRENT_STEP], "TextDocument:text")]
    assert texts == ["done: ok"]
