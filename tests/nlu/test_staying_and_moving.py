"""Waiting somewhere is being there; waiting after a move is no new task."""

from __future__ import annotations

import pytest
from nlu_helpers import frames_of

from chatbot.nlu.understand import Understander


@pytest.mark.parametrize(
    ("text", "place"),
    [
        ("Go and wait in the kitchen.", "kitchen"),
        ("Stay in the living room.", "living_room"),
        ("Go to the kitchen and wait.", "kitchen"),
        ("Get over to the dining table.", "dining_table"),
        ("get to the kitchen", "kitchen"),
    ],
)
def test_the_robot_goes_to_the_place(understander: Understander, text: str, place: str) -> None:
    assert frames_of(understander, text) == [("move", None, None, place)]


def test_wait_there_after_meeting_adds_no_task(understander: Understander) -> None:
    assert frames_of(understander, "Meet James at the counter and wait there.") == [
        ("find", "james", "counter", None)
    ]


def test_a_bare_wait_is_no_task(understander: Understander) -> None:
    understanding = understander.understand("wait")
    assert understanding.error is not None and not understanding.frames


def test_get_with_a_thing_still_fetches_it(understander: Understander) -> None:
    assert frames_of(understander, "Get the cup to the kitchen table.") == [
        ("put", "cup", None, "kitchen_table")
    ]


def test_make_your_way_is_a_move(understander: Understander) -> None:
    assert frames_of(understander, "make your way to the bedroom") == [
        ("move", None, None, "bedroom")
    ]
