"""A request that names no owner is served by things nobody owns ("a book" is not Mary's)."""

from __future__ import annotations

from asp_worlds import fact, two_rooms

from asp.goals import make_goal
from asp.initial_state import build_problem
from kb.frames import Action, Attr, Frame, Modifier
from kb.snapshot import KnowledgeSnapshot

MARYS_BOOK = [
    fact("isPlaced", "marys_book", "desk"),
    fact("inRoom", "marys_book", "study"),
    fact("graspable", "marys_book"),
    fact("owner", "marys_book", "mary"),
]
A_BOOK_IN_THE_KITCHEN = [
    fact("isPlaced", "book1", "kitchen_table"),
    fact("inRoom", "book1", "kitchen"),
    fact("graspable", "book1"),
]
PEOPLE = [("mary", "female", "Mary"), ("marys_book", "book", "marys book")]


def books(*, others: bool, searched: tuple[str, ...] = ()) -> KnowledgeSnapshot:
    entities = PEOPLE + ([("book1", "book")] if others else [])
    beliefs = MARYS_BOOK + (A_BOOK_IN_THE_KITCHEN if others else [])
    return two_rooms(entities, beliefs, searched=searched)


def candidates(frame: Frame, world: KnowledgeSnapshot) -> tuple[str, ...]:
    return build_problem(make_goal([frame], world), world).instances["book"]


def test_bring_me_a_book_takes_a_book_nobody_owns_though_marys_is_nearer() -> None:
    assert candidates(Frame(Action.BRING, object="book"), books(others=True)) == ("book1",)


def test_with_only_marys_book_known_the_robot_looks_for_another_book() -> None:
    found = candidates(Frame(Action.BRING, object="book"), books(others=False))
    assert found == ("book_a1",)


def test_marys_book_serves_when_nowhere_is_left_to_look() -> None:
    world = books(others=False, searched=("desk", "kitchen_table", "fridge"))
    assert candidates(Frame(Action.BRING, object="book"), world) == ("marys_book",)


def test_a_thing_may_go_to_its_own_owner() -> None:
    frame = Frame(Action.GIVE, object="book", goal="mary")
    assert "marys_book" in candidates(frame, books(others=True))


def test_bring_me_marys_book_is_marys_book() -> None:
    frame = Frame(Action.BRING, object="book", modifiers=(Modifier(Attr.OWNER, "book", "mary"),))
    assert candidates(frame, books(others=True)) == ("marys_book",)


def test_the_book_on_the_desk_is_the_one_there_whoever_owns_it() -> None:
    the_book = Frame(Action.BRING, object="book", source="desk",
                     modifiers=(Modifier(Attr.DETERMINER, "book", "definite"),))
    assert candidates(the_book, books(others=True)) == ("marys_book",)


def test_a_book_from_the_desk_is_not_marys() -> None:
    found = candidates(Frame(Action.BRING, object="book", source="desk"), books(others=True))
    assert found == ("book_a1",)
