"""What met the goal before the task began: "a book" wants one more, "the red book"
that Mary has already is done (issue 14: the robot went looking for another red book)."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from exec_fake_robot import FakeRobot
from exec_worlds import HOUSE, world

from asp.planner import Planner
from asp.run import events as ev
from asp.run.events import Outcome
from asp.run.executive import Executive
from kb.frames import Action, Attr, Frame, Modifier
from kb.store import KnowledgeBase
from kb.world import parse_world
from kb.worldspec import WorldSpec

MARY = "    - {id: mary, name: Mary, gender: female, room: study, near: desk}\n"


@pytest.fixture(scope="module")
def planner() -> Iterator[Planner]:
    yield Planner(time_limit_s=20.0)


def house(truth: str, known: str) -> WorldSpec:
    """Return the row house with Mary beside Jamie, in truth and in knowledge."""
    text = HOUSE.replace("TRUTH", truth).replace("KNOWN", known).replace("DOORS", "")
    person = "    - {id: jamie, name: Jamie, gender: male, room: study, near: desk}\n"
    return parse_world(text.replace(person, person + MARY), source="row_with_mary.yaml")


def book_for(goal: str, determiner: str, colour: str = "red") -> list[Frame]:
    return [
        Frame(
            Action.BRING,
            object="book",
            goal=goal,
            modifiers=(
                Modifier(Attr.COLOUR, "book", colour),
                Modifier(Attr.DETERMINER, "book", determiner),
            ),
        )
    ]


def run(spec: WorldSpec, planner: Planner, frames: list[Frame]) -> tuple[Outcome, FakeRobot]:
    robot = FakeRobot(spec)
    events: list[ev.ExecutiveEvent] = []
    outcome = Executive(KnowledgeBase.from_world(spec), robot, planner, [events.append]).run(
        frames
    )
    return outcome, robot


MARY_HAS_THE_RED_BOOK = "    - {id: book1, type: book, colour: red, held_by: mary}\n"
A_RED_BOOK_IN_THE_CUPBOARD = "    - {id: book2, type: book, colour: red, on: cupboard}\n"


A_BLUE_BOOK_ON_THE_DESK = "    - {id: book3, type: book, colour: blue, on: desk}\n"


def test_the_red_book_mary_has_already_is_done_with_nothing_done(planner: Planner) -> None:
    books = MARY_HAS_THE_RED_BOOK + A_BLUE_BOOK_ON_THE_DESK
    spec = house(books, books)
    outcome, robot = run(spec, planner, book_for("mary", "definite"))
    assert outcome.ok and robot.executed == []
    assert "Mary already has the red book" in outcome.reason


def test_a_red_book_for_mary_who_has_one_is_one_more(planner: Planner) -> None:
    truth = MARY_HAS_THE_RED_BOOK + A_RED_BOOK_IN_THE_CUPBOARD
    spec = house(truth, MARY_HAS_THE_RED_BOOK)
    outcome, robot = run(spec, planner, book_for("mary", "indefinite"))
    assert outcome.ok and [s.action for s in robot.executed][-1] == "give"


def test_the_red_book_is_the_free_one_when_mary_has_another(planner: Planner) -> None:
    both = MARY_HAS_THE_RED_BOOK + A_RED_BOOK_IN_THE_CUPBOARD
    spec = house(both, both)
    outcome, robot = run(spec, planner, book_for("mary", "definite"))
    assert outcome.ok
    assert [(s.action, s.args[0]) for s in robot.executed if s.action == "give"] == [
        ("give", "book2")
    ]


def test_a_place_reached_already_is_said_so(planner: Planner) -> None:
    spec = world()
    outcome, robot = run(spec, planner, [Frame(Action.MOVE, goal="study")])
    assert outcome.ok and robot.executed == []
    assert outcome.reason == "done: I'm already in the study; there was nothing to do"
