"""Scenarios 1 and 5 of the paper with the real SimRobot (pybullet DIRECT, headless)."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from asp.planner import Planner
from asp.run import events as ev
from asp.run.executive import Executive, Limits
from kb.frames import Action, Frame
from kb.store import KnowledgeBase
from kb.world import load_world
from kb.worldspec import WorldSpec

sim_robot = pytest.importorskip("sim.robot")
sim_script = pytest.importorskip("sim.script")


@pytest.fixture(scope="module")
def house() -> WorldSpec:
    return load_world()


@pytest.fixture(scope="module")
def scenario1(house: WorldSpec) -> Iterator[tuple[ev.Outcome, list[ev.ExecutiveEvent]]]:
    """Jamie asks for a coke "in the kitchen": the default house, no scripted events."""
    events: list[ev.ExecutiveEvent] = []
    with KnowledgeBase.from_world(house) as kb, sim_robot.SimRobot(house) as robot:
        executive = Executive(kb, robot, Planner(), [events.append], Limits(task_timeout_s=120))
        frames = [Frame(Action.BRING, object="coke", source="kitchen", goal="speaker")]
        yield executive.run(frames), events


def test_scenario_1_brings_jamie_a_coke(
    scenario1: tuple[ev.Outcome, list[ev.ExecutiveEvent]],
) -> None:
    outcome, events = scenario1
    assert outcome.ok
    gives = [e for e in events if isinstance(e, ev.StepDone) and e.step.action == "give"]
    assert gives and gives[-1].step.args[1] == "jamie"


def test_scenario_1_looks_on_the_kitchen_table_before_the_cupboard(
    scenario1: tuple[ev.Outcome, list[ev.ExecutiveEvent]],
) -> None:
    outcome, _ = scenario1
    assert outcome.searched.index("kitchen_table") < outcome.searched.index("cupboard")


def test_scenario_1_assumes_the_kitchen_table_first(
    scenario1: tuple[ev.Outcome, list[ev.ExecutiveEvent]],
) -> None:
    _, events = scenario1
    first = next(e for e in events if isinstance(e, ev.Assumed))
    assert first.place == "kitchen_table"


def test_scenario_5_reports_a_grasp_that_slipped_twice(house: WorldSpec) -> None:
    # The bowl is on the kitchen table (Jamie says so); both grasps of it slip.
    script = sim_script.load_script([{"do": "fail_grasp", "object": "bowl1", "times": 2}], house)
    with KnowledgeBase.from_world(house) as kb, sim_robot.SimRobot(house, script) as robot:
        executive = Executive(kb, robot, Planner(), [], Limits(task_timeout_s=120))
        outcome = executive.run(
            [Frame(Action.BRING, object="bowl", source="kitchen_table", goal="speaker")]
        )
    assert outcome.status is ev.OutcomeStatus.FAILED and "slipped" in outcome.reason
