"""Verbs people use for the robot's actions: stick / pop / drop off (put), stand by
(be near), swing by / pop over to (go)."""

from __future__ import annotations

import pytest

from chatbot.nlu.idioms import in_plain_words
from chatbot.nlu.understand import Understander
from kb.frames import Action


def test_a_quick_visit_is_a_go() -> None:
    assert in_plain_words("swing by the study") == "go to the study"


def test_pop_before_a_thing_is_left_a_put() -> None:
    assert in_plain_words("pop the pear in the fridge") == "pop the pear in the fridge"


def test_drop_off_before_the_thing_is_a_drop() -> None:
    assert in_plain_words("drop off the pear at the desk") == "drop the pear at the desk"


@pytest.mark.parametrize(
    "text", ["stick the pear on the desk", "pop the pear on the desk",
             "drop the pear off on the desk"],
)
def test_the_shipped_parser_reads_a_house_word_for_put(
    understander: Understander, text: str
) -> None:
    [frame] = understander.understand(text).frames
    assert (frame.action, frame.object, frame.goal) == (Action.PUT, "pear", "desk")


@pytest.mark.parametrize("text", ["go and stand by the counter", "go stand next to the counter"])
def test_the_shipped_parser_reads_standing_by_as_going_near(
    understander: Understander, text: str
) -> None:
    understanding = understander.understand(text)
    assert understanding.error is None, understanding.error
    [frame] = understanding.frames
    assert (frame.action, frame.goal) == (Action.MOVE, "counter")


def test_the_shipped_parser_reads_swing_by_as_a_move(understander: Understander) -> None:
    [frame] = understander.understand("swing by the bedroom").frames
    assert (frame.action, frame.goal) == (Action.MOVE, "bedroom")


def test_what_a_person_is_doing_is_no_task_of_the_robot(understander: Understander) -> None:
    understanding = understander.understand("Alex is sitting on the bed, bring him a pear")
    assert understanding.error is None, understanding.error


def test_coming_to_stand_somewhere_is_coming_there() -> None:
    assert in_plain_words("come over and stand by the desk") == "come by the desk"


def test_a_quick_stop_at_a_place_is_a_go() -> None:
    assert in_plain_words("stop off at the study") == "go at the study"


def test_the_shipped_parser_reads_come_and_stand_by_me_as_coming_to_the_speaker(
    understander: Understander,
) -> None:
    [frame] = understander.understand("come stand next to me").frames
    assert (frame.action, frame.goal) == (Action.MOVE, "speaker")
