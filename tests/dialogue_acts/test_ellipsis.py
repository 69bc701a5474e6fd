"""A "one" or a number with no noun gets the noun of the thing mentioned last."""

from __future__ import annotations

import pytest

from chatbot.dialogue_acts.ellipsis import with_nouns_restored
from chatbot.nlu.coref import Discourse
from chatbot.nlu.mentions import Mention, MentionKind
from kb.lexicon import Lexicon
from kb.store import KnowledgeBase
from kb.world import load_world


@pytest.fixture(scope="module")
def lexicon() -> Lexicon:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        return Lexicon.from_snapshot(kb.snapshot())


def _after_cups() -> Discourse:
    discourse = Discourse()
    discourse.remember(Mention(MentionKind.TYPE, "cups", 0, 2, "cup", "object", plural=True))
    discourse.remember(Mention(MentionKind.ENTITY, "Lisa", 0, 4, "lisa", "human"))
    return discourse


@pytest.mark.parametrize(("said", "meant"), [
    ("and bring me one too", "and bring me a cup too"),
    ("bring me the red one", "bring me the red cup"),
    ("give two to Mary and one to me", "give two cups to Mary and a cup to me"),
    ("Put two of them on the dining table", "Put two cups on the dining table"),
])
def test_the_noun_left_out_is_the_last_thing(said: str, meant: str, lexicon: Lexicon) -> None:
    assert with_nouns_restored(said, _after_cups(), lexicon) == meant


@pytest.mark.parametrize("said", ["bring me one apple", "bring me two apples", "one of the cups"])
def test_a_number_before_a_noun_is_left_alone(said: str, lexicon: Lexicon) -> None:
    assert with_nouns_restored(said, _after_cups(), lexicon) == said


def test_with_no_thing_mentioned_nothing_changes(lexicon: Lexicon) -> None:
    assert with_nouns_restored("bring me one", Discourse(), lexicon) == "bring me one"
