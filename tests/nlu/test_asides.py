"""Asides: reasons, comments and complaints said beside a command are not part of it."""

from __future__ import annotations

import pytest

from chatbot.nlu.asides import is_aside, without_asides
from chatbot.nlu.understand import Understander
from kb.frames import SPEAKER, Action


@pytest.mark.parametrize(
    "piece",
    ["I've lost them again", "we've got guests", "it's too heavy", "his battery's dead",
     "because I'm cold", "any of them is fine", "sorry to be a pain", "but I'm not sure",
     "if it is not difficult for you"],
)
def test_a_piece_about_someone_or_something_is_an_aside(piece: str) -> None:
    assert is_aside(piece)


@pytest.mark.parametrize(
    "piece",
    ["bring me a coke", "I'd like a coke", "I need you to find Mary", "he'd love the remote",
     "she is in the kitchen", "he might be in the kitchen", "can I get an apple", "Alex's cup"],
)
def test_a_request_or_where_someone_is_is_no_aside(piece: str) -> None:
    assert not is_aside(piece)


def test_the_asides_go_and_the_command_stays() -> None:
    assert without_asides("Find the keys, I've lost them again.") == "Find the keys"


def test_a_line_with_no_aside_is_left_alone() -> None:
    assert without_asides("bring me a coke, then go to the kitchen") is None


def test_a_line_of_asides_only_is_left_alone() -> None:
    assert without_asides("I'm tired, it's late") is None


def test_a_command_with_a_reason_beside_it_is_understood(understander: Understander) -> None:
    said = "Alex's cup - could you bring it to me? I want to wash it."
    understanding = understander.understand(said)
    assert understanding.ok
    assert [(f.action, f.goal) for f in understanding.frames] == [(Action.BRING, SPEAKER)]


def test_an_aside_keeps_where_it_says_someone_is(understander: Understander) -> None:
    said = "find James, he might be in the kitchen but I'm not sure"
    understanding = understander.understand(said)
    assert understanding.ok
    assert [(f.action, f.object) for f in understanding.frames] == [(Action.FIND, "james")]
