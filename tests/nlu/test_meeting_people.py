"""Meeting a person (GPSR's "meet", "join", "go see", "track down", "keep X company")
is finding them: a find frame with the person as its object."""

from __future__ import annotations

import pytest
from nlu_helpers import frames_of

from chatbot.nlu.idioms import in_plain_words
from chatbot.nlu.understand import Understander


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Meet Alex.", [("find", "alex", None, None)]),
        ("Meet Mary at the sofa.", [("find", "mary", "sofa", None)]),
        ("Join Mary in the living room.", [("find", "mary", "living_room", None)]),
        ("Go see Mary.", [("find", "mary", None, None)]),
        ("go and see James in the kitchen", [("find", "james", "kitchen", None)]),
        ("Go and meet James.", [("find", "james", None, None)]),
        ("Track down Mary.", [("find", "mary", None, None)]),
        ("Go keep James company in the kitchen.", [("find", "james", "kitchen", None)]),
    ],
)
def test_meeting_a_person_is_finding_them(
    understander: Understander, text: str, expected: list[tuple[object, ...]]
) -> None:
    assert frames_of(understander, text) == expected


def test_meet_then_bring_finds_the_person_and_gives_them_the_thing(
    understander: Understander,
) -> None:
    assert frames_of(understander, "Meet Alex in the bedroom and bring him a bowl.") == [
        ("find", "alex", "bedroom", None),
        ("bring", "bowl", None, "alex"),
    ]


def test_see_alone_is_no_task(understander: Understander) -> None:
    assert understander.understand("I see the cup.").error is not None


def test_a_capitalised_verb_before_a_name_is_read_as_the_verb(
    understander: Understander,
) -> None:
    assert frames_of(understander, "Approach Mary.") == [("move", None, None, "mary")]


def test_a_name_opening_a_sentence_stays_as_typed() -> None:
    assert in_plain_words("Mary is in the kitchen. Alex Smith too") == (
        "Mary is in the kitchen. Alex Smith too"
    )


def test_meet_up_with_seeks_the_person(understander: Understander) -> None:
    assert frames_of(understander, "meet up with Mary") == [("find", "mary", None, None)]
