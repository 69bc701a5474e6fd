"""The robot names a thing by what tells it apart, never by its id."""

from __future__ import annotations

from asp_worlds import fact, two_rooms

from asp.view import KnowledgeView, spoken

THINGS = [("book1", "book"), ("book2", "book"), ("cup_7", "cup"), ("mary", "female", "Mary")]
FACTS = [fact("colour", "book1", "blue"), fact("owner", "book2", "mary")]


def _view() -> KnowledgeView:
    return KnowledgeView(two_rooms(THINGS, FACTS))


def test_a_thing_with_a_colour_is_named_by_it() -> None:
    assert _view().label("book1") == "the blue book"


def test_a_thing_with_an_owner_is_theirs() -> None:
    assert _view().label("book2") == "Mary's book"


def test_a_thing_with_nothing_said_of_it_is_its_kind() -> None:
    assert _view().label("cup_7") == "the cup"


def test_spoken_entities_carry_the_words_for_text_built_from_names() -> None:
    entities = spoken(two_rooms(THINGS, FACTS))
    assert entities["book1"].name == "blue book" and entities["mary"].name == "Mary"
