"""A conflict on a later step, caught by the real SimRobot on the way (pybullet DIRECT)."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from asp import events as ev
from asp.executive import Executive, Limits
from asp.planner import Planner
from kb.frames import Action, Frame
from kb.store import KnowledgeBase
from kb.world import load_world

sim_robot = pytest.importorskip("sim.robot")
sim_script = pytest.importorskip("sim.script")

Run = tuple[ev.Outcome, list[ev.ExecutiveEvent]]


@pytest.fixture(scope="module")
def water_gone() -> Iterator[Run]:
    """A coke from the cupboard, then a water from the kitchen table, which has none."""
    house = load_world()
    script = sim_script.load_script([{"do": "remove", "object": "water1"}], house)
    events: list[ev.ExecutiveEvent] = []
    frames = [
        Frame(Action.BRING, object="coke", source="cupboard", goal="speaker"),
        Frame(Action.BRING, object="water", source="kitchen_table", goal="speaker"),
    ]
    with (
        KnowledgeBase.from_world(house) as kb,
        sim_robot.SimRobot(house, script, host="thread") as robot,
    ):
        executive = Executive(kb, robot, Planner(), [events.append], Limits(task_timeout_s=180))
        yield executive.run(frames), events


def kitchen_table_conflict(events: list[ev.ExecutiveEvent]) -> int:
    return next(
        i
        for i, e in enumerate(events)
        if isinstance(e, ev.Conflict) and "kitchen_table" in e.step.args
    )


def test_the_missing_water_is_a_conflict_on_a_later_step(water_gone: Run) -> None:
    _, events = water_gone
    conflict = events[kitchen_table_conflict(events)]
    assert isinstance(conflict, ev.Conflict) and conflict.later


def test_the_conflict_comes_before_the_robot_goes_to_the_kitchen_table(water_gone: Run) -> None:
    _, events = water_gone
    at = kitchen_table_conflict(events)
    started = [e for e in events[:at] if isinstance(e, ev.StepStarted)]
    assert started and all("kitchen_table" not in e.step.args for e in started)


def test_after_replanning_the_robot_never_goes_to_the_kitchen_table(water_gone: Run) -> None:
    _, events = water_gone
    steps = [e.step for e in events if isinstance(e, ev.StepStarted)]
    assert all("kitchen_table" not in s.args for s in steps)


def test_both_drinks_still_reach_jamie(water_gone: Run) -> None:
    outcome, _ = water_gone
    assert outcome.ok
