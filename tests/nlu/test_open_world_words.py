"""Names, kinds and places the robot did not know, read with the real pipeline."""

from __future__ import annotations

from nlu_helpers import frames_of, mods, read

from chatbot.nlu.understand import Understander


def test_a_stranger_to_serve_is_named_as_a_person_to_look_for(
    understander: Understander,
) -> None:
    result = read(understander, "Bring an apple to Priya")
    assert result.clarify is None and result.strangers == ("priya",)
    assert frames_of(understander, "Bring an apple to Priya") == [
        ("bring", "apple", None, "priya")
    ]


def test_where_a_served_person_is_becomes_a_find_there_first(
    understander: Understander,
) -> None:
    got = frames_of(understander, "Bring a coke to Mary in the dining room.")
    assert got == [("find", "mary", "dining_room", None), ("bring", "coke", None, "mary")]


def test_going_to_a_person_in_a_room_is_finding_them_there(
    understander: Understander,
) -> None:
    assert frames_of(understander, "Go to Mary in the bedroom.") == [
        ("find", "mary", "bedroom", None)
    ]


def test_a_noun_the_robot_never_heard_of_is_a_new_kind_to_fetch(
    understander: Understander,
) -> None:
    result = read(understander, "Bring me a towel.")
    assert result.error is None and result.new_kinds == ("towel",)


def test_what_is_said_of_a_bottle_is_said_of_the_water_in_it(
    understander: Understander,
) -> None:
    result = read(understander, "Bring me a big bottle of water.")
    assert ("size", "water", "big") in mods(result.frames[0])
