"""Dropping a part of a task that has already reached its goal changes nothing and
says so (issue 14: "actually skip the apple" after the task sent the robot looking for
another red book)."""

from __future__ import annotations

from asp.view import spoken
from chatbot.dialogue_acts.dropping import done_already, finished_part
from kb.frames import SPEAKER, Action, Attr, Frame, Modifier
from kb.store import KnowledgeBase
from kb.world import load_world

BOOK = Frame(
    Action.BRING,
    object="book",
    goal="mary",
    modifiers=(Modifier(Attr.COLOUR, "book", "red"), Modifier(Attr.DETERMINER, "book", "definite")),
)
APPLE = Frame(
    Action.BRING,
    object="apple",
    goal=SPEAKER,
    modifiers=(Modifier(Attr.DETERMINER, "apple", "indefinite"),),
    then=True,
)
GO_TO_THE_BEDROOM = Frame(Action.MOVE, goal="bedroom", then=True)


def test_the_task_that_reached_its_goal_is_finished() -> None:
    assert finished_part((BOOK, APPLE), (BOOK, APPLE))


def test_a_done_task_said_again_with_more_after_it_is_finished_too() -> None:
    # "and then go to the bedroom" ran only the move; the book and apple were done before
    assert finished_part((BOOK, APPLE, GO_TO_THE_BEDROOM), (GO_TO_THE_BEDROOM,))


def test_a_new_task_is_not_the_finished_one() -> None:
    assert not finished_part((APPLE,), (BOOK, APPLE, GO_TO_THE_BEDROOM))


def test_with_nothing_finished_no_task_is() -> None:
    assert not finished_part((BOOK, APPLE), ())


def test_dropping_a_done_part_says_what_was_done_and_that_nothing_runs() -> None:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        entities = spoken(kb.snapshot())
    assert done_already((APPLE,), entities) == (
        "I've already brought you an apple, and I'm not doing anything now,"
        " so there's nothing to change."
    )


def test_each_part_dropped_is_said_in_the_past() -> None:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        entities = spoken(kb.snapshot())
    said = done_already((BOOK, GO_TO_THE_BEDROOM), entities)
    assert said.startswith("I've already brought Mary the red book and gone to the bedroom,")
