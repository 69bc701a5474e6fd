"""Slips in verbs and room words written as one are mended, and the robot says so."""

from __future__ import annotations

import pytest
from nlu_helpers import frames_of, lexicon, read

from chatbot.nlu.spelling import nearest_word
from chatbot.nlu.understand import Understander


def test_a_verb_one_slip_away_is_read_as_the_verb() -> None:
    assert nearest_word("brign", lexicon()) == "bring"


def test_two_known_words_run_together_are_read_apart() -> None:
    assert nearest_word("livingroom", lexicon()) == "living room"


def test_a_form_of_a_known_verb_is_no_slip() -> None:
    assert nearest_word("placed", lexicon()) is None
    assert nearest_word("brings", lexicon()) is None


@pytest.mark.parametrize(
    ("text", "expected", "correction"),
    [
        ("brign me a coke", ("bring", "coke", None, "speaker"), ("brign", "bring")),
        ("fecth me a beer", ("bring", "beer", None, "speaker"), ("fecth", "fetch")),
        ("go to the livingroom", ("move", None, None, "living_room"),
         ("livingroom", "living room")),
    ],
)
def test_the_mended_command_is_planned_and_the_reading_said(
    understander: Understander, text: str, expected: tuple[object, ...],
    correction: tuple[str, str],
) -> None:
    assert frames_of(understander, text) == [expected]
    assert read(understander, text).corrections == (correction,)


def test_a_verb_far_from_every_known_one_is_still_unsupported(
    understander: Understander,
) -> None:
    understanding = read(understander, "blorp the cup")
    assert understanding.error is not None and "blorp" in understanding.error
