"""Only people are handed things; our furniture and rooms answer to the names people use."""

from __future__ import annotations

import pytest
from nlu_helpers import frames_of, read

from chatbot.nlu.understand import Understander


@pytest.mark.parametrize("text", ["Give the apple to the sofa.", "Hand the cup to the kitchen."])
def test_handing_a_thing_to_a_place_is_refused_with_the_reason(
    understander: Understander, text: str
) -> None:
    understanding = read(understander, text)
    assert not understanding.frames and understanding.error is not None
    assert "only to people" in understanding.error


def test_delivering_to_a_place_is_still_a_delivery(understander: Understander) -> None:
    assert frames_of(understander, "Deliver the cup to the kitchen.") == [
        ("give", "cup", None, "kitchen")
    ]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Put the cup on the coffee table.", ("put", "cup", None, "living_table")),
        ("Go to the second bedroom.", ("move", None, None, "guest_bedroom")),
    ],
)
def test_other_names_of_our_furniture_and_rooms(
    understander: Understander, text: str, expected: tuple[object, ...]
) -> None:
    assert frames_of(understander, text) == [expected]
