"""Courtesy and manner phrases name nothing to act on: the command around them stands."""

from __future__ import annotations

import pytest

from chatbot.nlu.idioms import in_plain_words
from chatbot.nlu.understand import Understander
from kb.frames import Action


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
