"""The scan of robot lines for internal names (robot_words.py) finds each kind of them."""

from __future__ import annotations

import pytest
from robot_words import internal_names


@pytest.mark.parametrize(
    "line",
    [
        "That didn't work: lisa_1 is not near guest_bed",  # ids with an underscore
        "I see apple1 on the counter",  # an id with its number glued on
        "moveIn(study, kitchen, door) was stopped",  # an action's atom
        "I will look at the cupboard (cupboard, kitchen)",  # an atom's arguments
    ],
)
def test_an_internal_name_in_a_robot_line_is_found(line: str) -> None:
    assert internal_names([line])


@pytest.mark.parametrize(
    "line",
    [
        "The cup is not on the kitchen table; next I'll look for the cup on the living table",
        "there was no coke where I looked: I searched the desk and the sofa. My hand is empty.",
        "I ran out of time (600 s) before bringing you the red cup.",
        "OK, I will bring Mary her book. I'm going into the kitchen.",
    ],
)
def test_plain_words_pass_the_scan(line: str) -> None:
    assert not internal_names([line])
