"""Set phrases reach the parser in plain words, and the user's text stays as typed."""

from __future__ import annotations

import pytest

from chatbot.nlu.idioms import in_plain_words
from chatbot.nlu.understand import Understander
from kb.frames import Action


def test_something_to_drink_is_a_drink() -> None:
    assert in_plain_words("Bring me something to drink, please") == "Bring me a drink, please"


def test_anything_to_eat_is_some_food() -> None:
    assert in_plain_words("get Mary anything to eat") == "get Mary some food"


def test_other_somethings_are_left_alone() -> None:
    assert in_plain_words("tell me something") == "tell me something"


@pytest.mark.parametrize(
    ("text", "goal"), [("bring me something to drink", "speaker"),
                       ("give Mary something to drink", "mary")]
)
def test_the_shipped_parser_reads_something_to_drink_as_a_drink(
    understander: Understander, text: str, goal: str
) -> None:
    understanding = understander.understand(text)
    assert understanding.text == text
    [frame] = understanding.frames
    assert (frame.object, frame.goal) == ("drink", goal)
    assert frame.action in (Action.BRING, Action.GIVE)
