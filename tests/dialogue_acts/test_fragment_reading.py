"""Fragments are read word by word: what they name, what they take back, what they do."""

from __future__ import annotations

import pytest

from chatbot.dialogue_acts.fragments import Mode, Part, Said, adds_to_task, read_fragment
from chatbot.nlu.coref import Discourse
from chatbot.nlu.mentions import Mention, MentionKind
from kb.frames import SPEAKER
from kb.lexicon import Lexicon
from kb.store import KnowledgeBase
from kb.world import load_world


@pytest.fixture(scope="module")
def lexicon() -> Lexicon:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        return Lexicon.from_snapshot(kb.snapshot())


def _read(text: str, lexicon: Lexicon, discourse: Discourse | None = None) -> tuple:
    fragment = read_fragment(text, lexicon, discourse or Discourse())
    assert fragment is not None
    return fragment.mode, fragment.said


def test_a_person_with_too_adds(lexicon: Lexicon) -> None:
    assert _read("Mary too", lexicon) == (Mode.ADD, (Said(Part.PERSON, "mary"),))


def test_a_thing_for_me_after_and_adds(lexicon: Lexicon) -> None:
    mode, said = _read("and a beer for me", lexicon)
    assert mode is Mode.ADD
    assert [(s.part, s.name) for s in said] == [(Part.THING, "beer"), (Part.PERSON, SPEAKER)]


def test_not_takes_back_the_person_after_it(lexicon: Lexicon) -> None:
    mode, said = _read("No, not James, Mary.", lexicon)
    assert mode is Mode.REPLACE
    assert [(s.name, s.negated) for s in said] == [("james", True), ("mary", False)]


def test_a_number_alone_replaces_the_count(lexicon: Lexicon) -> None:
    assert _read("actually three", lexicon) == (Mode.REPLACE, (Said(Part.NUMBER, number=3),))


def test_one_not_two_is_two_numbers_the_second_taken_back(lexicon: Lexicon) -> None:
    _, said = _read("one, not two", lexicon)
    assert [(s.number, s.negated) for s in said] == [(1, False), (2, True)]


def test_the_blue_one_is_a_quality(lexicon: Lexicon) -> None:
    _, said = _read("the blue one too", lexicon)
    assert [(s.part, s.colour) for s in said] == [(Part.QUALITY, "blue")]


def test_a_colour_with_no_noun_after_it_that_names_a_thing_is_the_thing(lexicon: Lexicon) -> None:
    _, said = _read("and an orange too", lexicon)
    assert [(s.part, s.name) for s in said] == [(Part.THING, "orange")]


def test_her_is_the_person_mentioned_last(lexicon: Lexicon) -> None:
    discourse = Discourse()
    discourse.remember(Mention(MentionKind.ENTITY, "Mary", 0, 1, "mary", "human", gender="female"))
    _, said = _read("and her a coke", lexicon, discourse)
    assert [s.name for s in said] == ["mary", "coke"]


def test_a_thing_said_alone_may_narrow_the_thing_asked_for(lexicon: Lexicon) -> None:
    mode, said = _read("an orange is fine", lexicon)
    assert mode is Mode.REFINE and [s.name for s in said] == ["orange"]


def test_a_slip_in_a_word_of_a_known_phrase_is_mended(lexicon: Lexicon) -> None:
    mode, said = _read("i meant the dinning table", lexicon)
    assert mode is Mode.REPLACE and [s.name for s in said] == ["dining_table"]


def test_then_at_the_end_says_this_instead(lexicon: Lexicon) -> None:
    mode, said = _read("on the guest bed then", lexicon)
    assert mode is Mode.REPLACE and [s.name for s in said] == ["guest_bed"]


def test_a_thing_first_orders(lexicon: Lexicon) -> None:
    mode, said = _read("the coke first", lexicon)
    assert mode is Mode.FIRST and [s.name for s in said] == ["coke"]


def test_the_other_way_round_swaps(lexicon: Lexicon) -> None:
    assert _read("other way round", lexicon) == (Mode.SWAP, ())


@pytest.mark.parametrize("text", ["go to the kitchen", "she prefers pepsi", "Mary",
                                  "Mary is in the kitchen too"])
def test_a_command_a_statement_or_a_bare_name_is_no_fragment(text: str, lexicon: Lexicon) -> None:
    assert read_fragment(text, lexicon, Discourse()) is None


def test_a_command_ending_in_too_adds_to_the_task() -> None:
    assert adds_to_task("Bring me the beer too.") and not adds_to_task("bring me the beer")
