"""What the robot reports reaches the person without the KB's ids."""

from __future__ import annotations

from asp_worlds import two_rooms

from asp.run.plain_words import in_plain_words

WORLD = two_rooms([("lisa_1", "female", "Lisa")])


def test_ids_become_names_and_the_things_words() -> None:
    said = in_plain_words("lisa_1 is not near kitchen_table", WORLD)
    assert said == "Lisa is not near the kitchen table"


def test_an_article_already_there_is_not_doubled() -> None:
    assert in_plain_words("no cup on the kitchen_table", WORLD) == "no cup on the kitchen table"


def test_words_that_are_no_ids_stay_as_they_are() -> None:
    assert in_plain_words("the gripper closed on nothing", WORLD) == "the gripper closed on nothing"


def test_the_robot_speaks_of_itself_as_i() -> None:
    said = in_plain_words("the robot is at desk, not at fridge", WORLD)
    assert said == "I am at the desk, not at the fridge"


def test_a_quoted_id_loses_its_quotes() -> None:
    assert in_plain_words("'fridge' is full", WORLD) == "the fridge is full"


def test_a_door_is_named_by_the_rooms_it_joins() -> None:
    from asp.view import KnowledgeView

    assert KnowledgeView(WORLD).label("door1") == "the door between the study and the kitchen"
