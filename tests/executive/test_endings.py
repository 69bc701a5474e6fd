"""How a task that does not succeed ends: back at the speaker, or at once when the robot is gone."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field

import pytest
from exec_fake_robot import FakeRobot
from exec_worlds import kb_of, world

from asp.planner import Planner
from asp.run import events as ev
from asp.run.executive import Executive
from kb.frames import Action, Frame
from kb.robot import Observation, SkillOutcome, SkillStatus, Step

BRING_COKE = [Frame(Action.BRING, object="coke", goal="speaker")]
COKE_IN_CUPBOARD = "    - {id: coke1, type: coke, on: cupboard}"


@pytest.fixture(scope="module")
def planner() -> Iterator[Planner]:
    yield Planner(time_limit_s=20.0)


@dataclass
class DyingRobot:
    """The fake robot until its simulator dies, at the start of step ``dies_at``."""

    inner: FakeRobot
    dies_at: int
    calls: list[Step] = field(default_factory=list)

    def execute(self, step: Step, timeout_s: float) -> SkillOutcome:
        self.calls.append(step)
        if len(self.calls) >= self.dies_at:
            return SkillOutcome(step, SkillStatus.LOST, "the simulator stopped (its process ended)")
        return self.inner.execute(step, timeout_s)

    def observe(self) -> tuple[Observation, ...]:
        return ()

    def stop(self) -> None:
        self.inner.stop()

    def close(self) -> None:
        pass


def run_dying(planner: Planner, dies_at: int) -> tuple[ev.Outcome, DyingRobot, list[object]]:
    spec = world(truth=COKE_IN_CUPBOARD, known=COKE_IN_CUPBOARD)
    robot = DyingRobot(FakeRobot(spec), dies_at)
    events: list[object] = []
    outcome = Executive(kb_of(spec), robot, planner, [events.append]).run(BRING_COKE)
    return outcome, robot, events


def test_a_lost_robot_ends_the_task_without_another_step(planner: Planner) -> None:
    outcome, robot, _ = run_dying(planner, dies_at=2)
    assert outcome.status is ev.OutcomeStatus.FAILED
    assert len(robot.calls) == 2  # no retry, no way back


def test_a_lost_robot_says_the_simulator_stopped_once(planner: Planner) -> None:
    outcome, _, events = run_dying(planner, dies_at=2)
    failed = [e for e in events if isinstance(e, ev.StepFailed)]
    assert "simulator stopped" in outcome.reason
    assert all("simulator" not in e.reason for e in failed)


def test_a_search_that_runs_out_ends_back_at_the_speaker(planner: Planner) -> None:
    spec = world()
    robot = FakeRobot(spec)
    outcome = Executive(kb_of(spec), robot, planner).run(BRING_COKE)
    assert outcome.status is ev.OutcomeStatus.FAILED
    assert robot.executed[-1].action == "moveTo" and robot.executed[-1].args[0] == "jamie"


def test_a_failure_report_says_where_the_robot_looked_and_what_it_holds(
    planner: Planner,
) -> None:
    spec = world(truth=COKE_IN_CUPBOARD, known=COKE_IN_CUPBOARD)
    outcome = Executive(kb_of(spec), FakeRobot(spec, fail_grasps={"coke1": 2}), planner).run(
        BRING_COKE
    )
    assert "I looked at" in outcome.reason and "cupboard" in outcome.reason
    assert outcome.reason.endswith("My hand is empty.")


def test_a_thing_found_is_said_with_where_it_was_found() -> None:
    spec = world(truth="    - {id: coke1, type: coke, on: cupboard}")
    outcome = Executive(kb_of(spec), FakeRobot(spec), Planner()).run(
        [Frame(Action.FIND, object="coke")]
    )
    assert outcome.ok and outcome.reason == "done: find a coke (on the cupboard in the kitchen)"
