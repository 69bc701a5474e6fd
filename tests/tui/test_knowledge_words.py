"""Facts in words for the knowledge panel."""

from __future__ import annotations

from chatbot.knowledge_words import fact_words
from kb.facts import Fact
from kb.store import KnowledgeBase
from kb.world import load_world


def words(pred: str, *args: str) -> str:
    with KnowledgeBase.from_world(load_world()) as kb:
        return fact_words(Fact.of(pred, *args), kb.snapshot())


def test_a_thing_is_named_by_what_tells_it_apart_and_furniture_gets_the() -> None:
    assert words("isPlaced", "book1", "bookshelf") == "the blue book is on the bookshelf"
    assert words("owner", "marys_book", "mary") == "Mary's book belongs to Mary"


def test_people_are_named() -> None:
    assert words("isNear", "jamie", "desk") == "Jamie is near the desk"


def test_properties_read_as_adjectives() -> None:
    assert words("size", "book2", "big") == "the red book is big"


def test_the_grippers_are_the_robots() -> None:
    assert words("inHand", "book1", "hand") == "the blue book is in the robot's hand"
    assert words("empty", "hand") == "the robot's hand is empty"


def test_things_named_alike_are_numbered() -> None:
    with KnowledgeBase.from_world(load_world()) as kb:
        kb.add_entity("cup")
        second = kb.add_entity("cup")
        said = fact_words(Fact.of("isPlaced", second.id, "desk"), kb.snapshot())
    assert said == "the cup (2 of 2) is on the desk"
