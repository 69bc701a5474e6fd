"""The end-of-transcript checks that read the executive's events."""

from __future__ import annotations

from asp.run.events import Conflict, StepRef
from chatbot.engine import TaskRecord
from chatbot.replay import check
from chatbot.transcript import ActionPattern, Expectations, Held
from kb.types import TypeHierarchy
from sim.truth import TrueThing, Truth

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


def test_a_thing_held_of_another_colour_does_not_count() -> None:
    white = TrueThing("cup1", "cup", "object", held_by="jamie", colour="white")
    truth = Truth(things=(white,), robot_room="study", robot_near=None)
    types = TypeHierarchy()
    red = Expectations(held=(Held("jamie", "cup", colour="red"),))
    assert check(red, [], truth, [], types) == ["jamie holds 0 red cup, expected at least 1"]
    white_cup = Expectations(held=(Held("jamie", "cup", colour="white"),))
    assert check(white_cup, [], truth, [], types) == []
