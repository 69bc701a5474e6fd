"""Which facts rule each other out (kb/consistency.py), without a database."""

from __future__ import annotations

from kb.consistency import conflicts
from kb.facts import Fact, Pred
from kb.roles import ENTITY_ARGS

ROBOTS = frozenset({"robot"})


def f(pred: str, *args: str) -> Fact:
    return Fact.of(pred, *args)


def test_an_object_on_one_place_is_not_on_another() -> None:
    assert conflicts(f("isPlaced", "cup", "table"), f("isPlaced", "cup", "shelf"), ROBOTS)


def test_an_object_held_by_the_robot_is_in_its_gripper_too() -> None:
    assert not conflicts(f("isHeld", "cup", "robot"), f("inHand", "cup", "hand"), ROBOTS)


def test_an_object_held_by_a_person_is_not_in_the_robots_gripper() -> None:
    assert conflicts(f("isHeld", "cup", "mary"), f("inHand", "cup", "hand"), ROBOTS)


def test_a_held_object_is_in_no_room() -> None:
    assert conflicts(f("inHand", "cup", "hand"), f("inRoom", "cup", "kitchen"), ROBOTS)
    assert conflicts(f("inRoom", "cup", "kitchen"), f("isHeld", "cup", "mary"), ROBOTS)


def test_a_gripper_holds_one_object() -> None:
    assert conflicts(f("inHand", "cup", "hand"), f("inHand", "coke", "hand"), ROBOTS)


def test_a_full_gripper_is_not_empty() -> None:
    assert conflicts(f("empty", "hand"), f("inHand", "cup", "hand"), ROBOTS)
    assert conflicts(f("inHand", "cup", "hand"), f("empty", "hand"), ROBOTS)


def test_colour_has_one_value() -> None:
    assert conflicts(f("colour", "cup", "red"), f("colour", "cup", "blue"), ROBOTS)


def test_facts_about_different_things_do_not_conflict() -> None:
    assert not conflicts(f("isPlaced", "cup", "table"), f("isPlaced", "coke", "shelf"), ROBOTS)


def test_a_door_fact_rules_nothing_out() -> None:
    assert not conflicts(f("open", "door1"), f("door", "door1", "hall", "den"), ROBOTS)


def test_a_fact_does_not_conflict_with_itself() -> None:
    assert not conflicts(f("inRoom", "cup", "hall"), f("inRoom", "cup", "hall"), ROBOTS)


def test_every_predicate_says_which_arguments_are_entities() -> None:
    assert set(ENTITY_ARGS) == set(Pred)
