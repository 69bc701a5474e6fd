"""Courtesy and manner phrases name nothing to act on: the command around them stands."""

from __future__ import annotations

import pytest

from chatbot.nlu.idioms import in_plain_words
from chatbot.nlu.understand import Understander
from kb.frames import Action, Attr


def test_so_kind_as_to_is_please() -> None:
    assert in_plain_words("could you be so kind as to find Alex") == "please find Alex"


def test_a_softener_opening_the_sentence_goes_with_its_comma() -> None:
    assert in_plain_words("If it isn't too much trouble, find Alex") == "find Alex"


def test_a_softener_closing_the_sentence_goes() -> None:
    assert in_plain_words("find Alex whenever you have a minute") == "find Alex"


def test_if_you_could_before_the_task_is_the_request_itself() -> None:
    assert in_plain_words("if you could find Alex") == "if you could find Alex"


def test_somewhere_before_a_place_is_the_place() -> None:
    assert in_plain_words("find a pear somewhere on the counter") == "find a pear on the counter"


@pytest.mark.parametrize(
    "text",
    ["would you be kind enough to bring me a pear",
     "bring me a pear, one at a time",
     "bring me a pear for later",
     "be an angel and bring me a pear"],
)
def test_the_shipped_parser_reads_the_delivery_around_a_manner_phrase(
    understander: Understander, text: str
) -> None:
    understanding = understander.understand(text)
    assert understanding.error is None, understanding.error
    [frame] = understanding.frames
    assert (frame.action, frame.object, frame.goal) == (Action.BRING, "pear", "speaker")


def test_a_request_asked_as_a_negative_question_has_no_not() -> None:
    assert in_plain_words("cant you find Alex") == "could you find Alex"


def test_a_reminder_is_the_request() -> None:
    assert in_plain_words("don't forget to find Alex") == "please find Alex"


def test_what_the_speaker_cannot_find_is_what_to_find() -> None:
    assert in_plain_words("I can't find my pear") == "please find my pear"


def test_a_thing_not_wanted_is_a_thing_not_to_bring() -> None:
    assert in_plain_words("I don't want a pear") == "don't bring me a pear"


def test_not_wanting_the_robot_to_act_is_a_dont() -> None:
    assert in_plain_words("I don't want you to go") == "don't go"


def test_the_shipped_parser_brings_the_thing_wanted_beside_one_not_wanted(
    understander: Understander,
) -> None:
    understanding = understander.understand("i dont want a pear, bring me an apple")
    assert understanding.error is None, understanding.error
    wanted = [f.object for f in understanding.frames
              if not any(m.attr is Attr.NEGATION for m in f.modifiers)]
    assert wanted == ["apple"]


def test_the_shipped_parser_reads_what_a_thing_is_for_as_nothing_to_do(
    understander: Understander,
) -> None:
    understanding = understander.understand("get me some chips for the movie")
    assert understanding.error is None, understanding.error
    assert not understanding.unread


def test_the_shipped_parser_names_back_an_unknown_person_a_thing_is_for(
    understander: Understander,
) -> None:
    assert understander.understand("bring me a pear for the blorp").unread == ("blorp",)
