"""Keeping a thing in hand, and carrying it "over to" someone, in the words people use."""

from __future__ import annotations

import pytest

from chatbot.nlu.idioms import in_plain_words
from chatbot.nlu.understand import Understander
from kb.frames import Action


@pytest.mark.parametrize(
    ("typed", "plain"),
    [("grab an apple and hold on to it", "grab an apple and hold it"),
     ("hang onto the cup", "hold the cup"),
     ("keep it in your hand till I say", "hold it"),
     ("get hold of a beer", "get a beer")],
)
def test_keeping_a_thing_is_holding_it(typed: str, plain: str) -> None:
    assert in_plain_words(typed) == plain


def test_over_to_a_person_is_to_them(understander: Understander) -> None:
    frames = understander.understand("Take the green book over to Mary").frames
    assert [(f.action, f.goal) for f in frames][-1] == (Action.BRING, "mary")


def test_through_to_a_room_is_to_it(understander: Understander) -> None:
    [frame] = understander.understand("Take a bowl through to the dining room").frames
    assert (frame.object, frame.goal) == ("bowl", "dining_room")


@pytest.mark.parametrize(
    ("typed", "plain"),
    [("see if there is a cup in the kitchen", "look for a cup in the kitchen"),
     ("check whether there are any apples", "look for any apples"),
     ("check if Mary is in the bedroom", "look for Mary in the bedroom")],
)
def test_checking_whether_something_is_there_is_looking_for_it(typed: str, plain: str) -> None:
    assert in_plain_words(typed) == plain


@pytest.mark.parametrize(
    ("typed", "plain"),
    [("would you mind fetching the cup", "please fetch the cup"),
     ("do you mind getting me a coke", "please get me a coke"),
     ("could you check on Mary", "could you find Mary")],
)
def test_requests_in_other_shapes_are_said_plainly(typed: str, plain: str) -> None:
    assert in_plain_words(typed) == plain
