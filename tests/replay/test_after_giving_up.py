"""A command that extends what the robot said it could not do is the new part alone:
"ok, then bring me a coke" after "there was no pepsi where I looked" does not search for
the pepsi again (issue 14: failures come back to the person, who settles for the rest)."""

from __future__ import annotations

from asp.run.events import OutcomeStatus
from chatbot.engine import GAVE_UP, added_after_giving_up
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


def test_after_giving_up_only_what_the_command_adds_is_done() -> None:
    assert added_after_giving_up((PEPSI,), (PEPSI, COKE)) == (COKE,)


def test_what_was_given_up_asked_for_again_is_tried_again() -> None:
    assert added_after_giving_up((PEPSI,), (PEPSI,)) == ()


def test_a_new_command_after_giving_up_is_not_cut() -> None:
    assert added_after_giving_up((PEPSI,), (COKE,)) == ()


def test_with_nothing_given_up_nothing_is_cut() -> None:
    assert added_after_giving_up((), (PEPSI, COKE)) == ()


def test_a_task_that_failed_or_ran_out_of_time_is_given_up_and_a_stopped_one_is_not() -> None:
    assert {OutcomeStatus.FAILED, OutcomeStatus.TIMEOUT} <= GAVE_UP
    assert OutcomeStatus.STOPPED not in GAVE_UP
