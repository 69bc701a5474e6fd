"""The end-of-transcript checks that read the executive's events."""

from __future__ import annotations

from asp.run.events import Conflict, StepRef
from chatbot.engine import TaskRecord
from chatbot.replay import check
from chatbot.transcript import ActionPattern, Expectations
from kb.types import TypeHierarchy
from sim.truth import Truth

EXPECT = Expectations(later_conflicts=(ActionPattern("findObj", ("_", "counter")),))


def task_with(later: bool) -> TaskRecord:
    task = TaskRecord(frames=())
    step = StepRef(2, "findObj", ("pepsi_1", "counter"), "look for the pepsi on the counter")
    task.conflicts.append(Conflict(step, (), later))
    return task


def no_truth() -> Truth:
    return Truth(things=(), robot_room="study", robot_near=None)


def test_a_conflict_caught_while_the_step_was_still_ahead_passes() -> None:
    assert check(EXPECT, [task_with(later=True)], no_truth(), [], TypeHierarchy()) == []


def test_a_conflict_found_only_on_the_next_step_does_not_pass() -> None:
    problems = check(EXPECT, [task_with(later=False)], no_truth(), [], TypeHierarchy())
    assert problems == ["no conflict caught ahead on findObj(_, counter); caught ahead: none"]
