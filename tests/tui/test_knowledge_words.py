"""Facts in words for the knowledge panel."""

from __future__ import annotations

from chatbot.knowledge_words import fact_words
from kb.facts import Fact
from kb.store import KnowledgeBase
from kb.world import load_world


def words(pred: str, *args: str) -> str:
    with KnowledgeBase.from_world(load_world()) as kb:
        return fact_words(Fact.of(pred, *args), kb.snapshot())


def test_an_object_keeps_its_id_and_furniture_gets_the() -> None:
    assert words("isPlaced", "book1", "bookshelf") == "book1 is on the bookshelf"


def test_people_are_named() -> None:
    assert words("isNear", "jamie", "desk") == "Jamie is near the desk"


def test_properties_read_as_adjectives() -> None:
    assert words("colour", "book2", "red") == "book2 is red"


def test_the_grippers_are_the_robots() -> None:
    assert words("inHand", "book1", "hand") == "book1 is in the robot's hand"
    assert words("empty", "hand") == "the robot's hand is empty"
