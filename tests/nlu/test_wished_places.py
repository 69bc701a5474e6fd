"""A need or wish with a place on furniture is a put there, not a delivery."""

from __future__ import annotations

from chatbot.nlu.understand import Understander
from kb.frames import Action


def test_a_wish_with_a_place_on_furniture_is_a_put(understander: Understander) -> None:
    [frame] = understander.understand("I want the book on the nightstand").frames
    assert (frame.action, frame.object, frame.goal) == (Action.PUT, "book", "nightstand")


def test_a_wish_with_where_it_comes_from_is_still_a_delivery(understander: Understander) -> None:
    [frame] = understander.understand("I want the book from the nightstand").frames
    assert (frame.action, frame.goal) == (Action.BRING, "speaker")
