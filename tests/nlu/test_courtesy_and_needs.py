"""Politeness, thanks and needs said around a command: the command is read, nothing is
named back as not understood, and a need said alone asks for a thing that meets it."""

from __future__ import annotations

import pytest
from nlu_helpers import frames_of, read

from chatbot.nlu.understand import Understander


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Hi there! Would it be possible to take a cup to Mary?", ("bring", "cup", None, "mary")),
        (
            "Sorry to bother you, but could you bring some water to James?",
            ("bring", "water", None, "james"),
        ),
        ("bring me a coke, thank you very much", ("bring", "coke", None, "speaker")),
        ("Excuse me, could you bring me a cup?", ("bring", "cup", None, "speaker")),
    ],
)
def test_the_command_inside_courtesies_is_read_whole(
    understander: Understander, text: str, expected: tuple[object, ...]
) -> None:
    understanding = read(understander, text)
    assert understanding.ok and understanding.unread == (), understanding.to_json()
    assert frames_of(understander, text) == [expected]


def test_thanks_after_a_command_is_no_second_thing_to_give(understander: Understander) -> None:
    text = "Alright, so, go to the living room, find Mary and give her a coke, thanks."
    assert frames_of(understander, text)[-1] == ("give", "coke", None, "mary")


def test_a_need_beside_a_command_only_explains_it(understander: Understander) -> None:
    understanding = read(understander, "I'm thirsty. Bring me a coke please.")
    assert understanding.unread == ()
    assert frames_of(understander, "I'm thirsty. Bring me a coke please.") == [
        ("bring", "coke", None, "speaker")
    ]


@pytest.mark.parametrize(
    ("text", "kind"),
    [("I'm thirsty.", "drink"), ("I'm hungry.", "food"), ("We're starving!", "food")],
)
def test_a_need_said_alone_asks_for_a_thing_that_meets_it(
    understander: Understander, text: str, kind: str
) -> None:
    assert frames_of(understander, text) == [("bring", kind, None, "speaker")]


def test_a_need_denied_asks_for_nothing(understander: Understander) -> None:
    assert not read(understander, "I'm not hungry.").frames


def test_someone_elses_hunger_is_met_for_them(understander: Understander) -> None:
    assert frames_of(understander, "Mary is hungry.") == [("bring", "food", None, "mary")]


def test_someone_elses_hunger_denied_asks_for_nothing(understander: Understander) -> None:
    assert not read(understander, "Mary isn't hungry.").frames


@pytest.mark.parametrize(
    "text",
    [
        "Hey robot, I was wondering if you could bring me a beer",
        "Could you please, if it's not too much trouble, bring me a beer?",
        "Good morning! Please bring me a beer.",
        "plese bring me a beer",
    ],
)
def test_more_courtesies_leave_the_command_whole(understander: Understander, text: str) -> None:
    understanding = read(understander, text)
    assert understanding.unread == (), understanding.to_json()
    assert frames_of(understander, text) == [("bring", "beer", None, "speaker")]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("bring james a bowl pls", ("bring", "bowl", None, "james")),
        ("give james the cup thanks", ("give", "cup", None, "james")),
        ("gimme the book", ("give", "book", None, "speaker")),
    ],
)
def test_a_courtesy_closing_the_command_is_not_the_thing(
    understander: Understander, text: str, expected: tuple[object, ...]
) -> None:
    assert frames_of(understander, text) == [expected]
    assert read(understander, text).unread == ()
