"""Robot steps from plan steps: refs, renaming, and the watchdog for a hanging skill."""

from __future__ import annotations

import threading

from exec_worlds import kb_of, world

from asp.actions import Assumed
from asp.result import PlanStep
from asp.run.steps import execute_with_watchdog, rename_step, robot_step
from kb.facts import Fact, Pred
from kb.robot import Observation, SkillOutcome, SkillStatus, Step

PICK = PlanStep(
    1,
    "pickup",
    ("coke_a1", "cupboard", "hand"),
    frozenset({Fact.of("isPlaced", "coke_a1", "cupboard")}),
    frozenset(),
    frozenset({Fact.of("inHand", "coke_a1", "hand")}),
    frozenset({Fact.of("isPlaced", "coke_a1", "cupboard")}),
    frozenset({Assumed(Fact.of("isPlaced", "coke_a1", "cupboard"))}),
)


class Hanging:
    """A robot whose skills never end by themselves; a stop before one starts is lost."""

    def __init__(self) -> None:
        self.stopped = threading.Event()

    def execute(self, step: Step, timeout_s: float) -> SkillOutcome:
        self.stopped.clear()
        self.stopped.wait(10.0)
        return SkillOutcome(step, SkillStatus.STOPPED, "stopped")

    def observe(self) -> tuple[Observation, ...]:
        return ()

    def stop(self) -> None:
        self.stopped.set()

    def close(self) -> None:
        pass


class Broken(Hanging):
    def execute(self, step: Step, timeout_s: float) -> SkillOutcome:
        raise RuntimeError("the arm controller crashed")


def test_renaming_a_step_renames_its_args_and_facts() -> None:
    renamed = rename_step(PICK, {"coke_a1": "coke_3"})
    assert renamed.args[0] == "coke_3"
    assert Fact.of("inHand", "coke_3", "hand") in renamed.add
    assert Assumed(Fact.of("isPlaced", "coke_3", "cupboard")) in renamed.expected_state_after


def test_a_robot_step_describes_its_object_by_label() -> None:
    kb = kb_of(world(known="    - {id: coke1, type: coke, on: cupboard, colour: red}"))
    step = robot_step(rename_step(PICK, {"coke_a1": "coke1"}), kb.snapshot())
    (ref,) = step.refs
    assert (ref.id, ref.label, ref.colour) == ("coke1", "coke", None)


def test_a_robot_step_passes_on_what_the_task_asks_of_the_object() -> None:
    kb = kb_of(world(known="    - {id: coke1, type: coke, on: cupboard}"))
    step = robot_step(
        rename_step(PICK, {"coke_a1": "coke1"}), kb.snapshot(), {"coke1": {Pred.COLOUR: "red"}}
    )
    assert step.refs[0].colour == "red"


def test_a_hanging_skill_is_cut_off_with_a_timeout() -> None:
    robot = Hanging()
    outcome = execute_with_watchdog(robot, Step("moveTo", ("desk", "study")), 0.05, 0.05)
    assert outcome.status is SkillStatus.TIMEOUT and robot.stopped.is_set()


def test_a_robot_that_raises_gives_a_failed_outcome_naming_the_error() -> None:
    outcome = execute_with_watchdog(Broken(), Step("moveTo", ("desk", "study")), 1.0, 0.1)
    assert outcome.status is SkillStatus.FAILED and "crashed" in outcome.reason


def test_a_stop_requested_before_the_skill_starts_still_stops_it() -> None:
    stop = threading.Event()
    stop.set()
    robot = Hanging()
    outcome = execute_with_watchdog(robot, Step("moveTo", ("desk", "study")), 5.0, 1.0, stop)
    assert outcome.status is SkillStatus.STOPPED
