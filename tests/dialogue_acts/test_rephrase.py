"""Turns in words the acts do not read are put in words they do."""

from __future__ import annotations

from chatbot.dialogue_acts.dropping import first_of, put_first
from chatbot.dialogue_acts.rephrase import in_dialogue_words
from kb.frames import Action, Frame


def test_i_meant_is_a_correction_of_what_was_said() -> None:
    assert in_dialogue_words("Oops, I said Alex but I meant James.") == "no, not Alex, James"


def test_do_it_after_all_carries_on() -> None:
    assert in_dialogue_words("actually yes, do it after all") == "carry on"


def test_should_be_a_quality_is_the_one_of_that_quality() -> None:
    assert in_dialogue_words("The apple should be a green one.") == "the green one"


def test_a_closing_softener_asks_nothing_more() -> None:
    assert in_dialogue_words("the blue one if you can") == "the blue one"


def test_add_n_more_is_n_more() -> None:
    assert in_dialogue_words("Add two more.") == "two more."


def test_at_least_before_a_verb_is_the_request_itself() -> None:
    assert in_dialogue_words("then at least fetch me a bowl") == "then fetch me a bowl"


def test_at_least_before_a_count_stays_a_count() -> None:
    assert in_dialogue_words("bring me at least two apples") == "bring me at least two apples"


def test_the_part_said_first_goes_first_and_the_rest_after() -> None:
    coke, pepsi = Frame(Action.BRING, object="coke"), Frame(Action.BRING, object="pepsi")
    assert first_of("No, the pepsi first.") == "pepsi"
    then_coke = Frame(Action.BRING, object="coke", then=True)
    assert put_first((pepsi,), (coke, pepsi)) == (pepsi, then_coke)
