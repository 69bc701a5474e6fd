"""A command that extends a task the robot gave up on is the new part alone: "ok, then
bring me a coke" after "there was no pepsi where I looked" does not search for the
pepsi again (issue 14: failures come back to the person, who settles for the rest)."""

from __future__ import annotations

from asp.run.events import Outcome, OutcomeStatus
from chatbot.engine import TaskRecord, added_after_giving_up
from kb.frames import SPEAKER, Action, Attr, Frame, Modifier

PEPSI = Frame(
    Action.BRING,
    object="pepsi",
    goal=SPEAKER,
    modifiers=(Modifier(Attr.DETERMINER, "pepsi", "indefinite"),),
)
COKE = Frame(
    Action.BRING,
    object="coke",
    goal=SPEAKER,
    modifiers=(Modifier(Attr.DETERMINER, "coke", "indefinite"),),
    then=True,
)


def ended(status: OutcomeStatus) -> TaskRecord:
    return TaskRecord((PEPSI,), outcome=Outcome(status, "there was no pepsi where I looked"))


def test_after_a_failed_task_only_what_the_command_adds_is_done() -> None:
    assert added_after_giving_up(ended(OutcomeStatus.FAILED), (PEPSI, COKE)) == (COKE,)


def test_after_a_task_that_ran_out_of_time_only_the_added_part_is_done() -> None:
    assert added_after_giving_up(ended(OutcomeStatus.TIMEOUT), (PEPSI, COKE)) == (COKE,)


def test_a_stopped_task_extended_is_kept_whole() -> None:
    assert added_after_giving_up(ended(OutcomeStatus.STOPPED), (PEPSI, COKE)) == ()


def test_the_failed_task_asked_for_again_is_tried_again() -> None:
    assert added_after_giving_up(ended(OutcomeStatus.FAILED), (PEPSI,)) == ()


def test_a_new_task_after_a_failure_is_not_cut() -> None:
    assert added_after_giving_up(ended(OutcomeStatus.FAILED), (COKE,)) == ()


def test_a_task_still_running_has_no_ending_to_cut() -> None:
    assert added_after_giving_up(TaskRecord((PEPSI,)), (PEPSI, COKE)) == ()
