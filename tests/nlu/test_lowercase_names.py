"""A name typed in lower case where only a person can stand is read as a name."""

from __future__ import annotations

from nlu_helpers import lexicon

from chatbot.nlu.lowercase_names import with_names_capitalised


def test_a_stranger_met_in_a_room_is_a_name() -> None:
    assert with_names_capitalised("meet lisa in the guest room", lexicon()) == (
        "meet Lisa in the guest room"
    )


def test_a_known_person_handed_a_thing_is_a_name() -> None:
    assert with_names_capitalised("give jamie a bowl", lexicon()) == "give Jamie a bowl"


def test_a_thing_after_a_verb_stays_a_thing() -> None:
    assert with_names_capitalised("bring cup to the kitchen", lexicon()) == (
        "bring cup to the kitchen"
    )


def test_a_plural_is_no_name() -> None:
    assert with_names_capitalised("find keys in the kitchen", lexicon()) == (
        "find keys in the kitchen"
    )


def test_a_word_of_the_house_is_no_name() -> None:
    assert with_names_capitalised("find the cup in the kitchen", lexicon()) == (
        "find the cup in the kitchen"
    )
