"""A choice of kinds left to the robot is one thing of the kind both are of."""

from __future__ import annotations

import pytest

from chatbot.nlu.either import with_either_kind
from kb.lexicon import Lexicon
from kb.store import KnowledgeBase
from kb.world import load_world


@pytest.fixture(scope="module")
def lexicon() -> Lexicon:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        return Lexicon.from_snapshot(kb.snapshot())


def test_two_fruits_either_way_are_a_fruit(lexicon: Lexicon) -> None:
    said = "bring me an apple or an orange, either's fine"
    assert with_either_kind(said, lexicon) == "bring me a fruit"


def test_two_drinks_are_a_drink(lexicon: Lexicon) -> None:
    assert with_either_kind("get me a coke or a pepsi", lexicon) == "get me a drink"


def test_kinds_with_nothing_narrower_in_common_stay(lexicon: Lexicon) -> None:
    assert with_either_kind("bring me a coke or a book", lexicon) == "bring me a coke or a book"
