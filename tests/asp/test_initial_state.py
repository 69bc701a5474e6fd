"""Algorithm 1: only what the goal needs, assumed instances until counts are met."""

from __future__ import annotations

from asp_worlds import coke_on, fact, two_rooms

from asp.actions import Assumed, Kind
from asp.goals import make_goal
from asp.initial_state import build_problem
from kb.frames import Action, Attr, Frame, Modifier
from kb.snapshot import Source


def problem(frames: list[Frame], world=None):  # type: ignore[no-untyped-def]
    world = world or two_rooms()
    return build_problem(make_goal(frames, world), world)


def test_a_known_instance_is_used_without_assuming_anything() -> None:
    entities, facts = coke_on("fridge", "kitchen")
    p = problem([Frame(Action.BRING, object="coke")], two_rooms(entities, facts))
    assert p.instances["coke"] == ("coke1",)
    assert p.assumed == ()


def test_objects_the_goal_does_not_need_are_left_out() -> None:
    entities, facts = coke_on("fridge", "kitchen")
    books = [(f"book{i}", "book") for i in range(50)]
    placed = [fact("isPlaced", f"book{i}", "desk") for i in range(50)]
    p = problem([Frame(Action.BRING, object="coke")], two_rooms(entities + books, facts + placed))
    assert p.domains[Kind.OBJECT] == ("coke1",)
    assert not any("book" in str(a) for a in p.init)


def test_assumed_instances_are_added_until_the_count_is_met() -> None:
    entities, facts = coke_on("fridge", "kitchen")
    frame = Frame(Action.BRING, object="coke", modifiers=(Modifier(Attr.NUMBER, "coke", 3),))
    p = problem([frame], two_rooms(entities, facts))
    assert p.instances["coke"] == ("coke1", "coke_a1", "coke_a2")
    assert all(e.assumed for e in p.assumed)


def test_an_assumed_instance_inherits_graspable_and_the_goals_constraints() -> None:
    frame = Frame(Action.BRING, object="cup", modifiers=(Modifier(Attr.COLOUR, "cup", "red"),))
    p = problem([frame], two_rooms())
    assert {fact("graspable", "cup_a1"), fact("colour", "cup_a1", "red")} <= p.init


def test_an_assumed_instance_is_assumed_at_the_frames_source() -> None:
    p = problem([Frame(Action.BRING, object="coke", source="fridge")])
    assert Assumed(fact("isPlaced", "coke_a1", "fridge")) in p.init
    assert p.new_assumptions[0].source is Source.GOAL


def test_a_known_instance_elsewhere_waits_while_the_source_is_unsearched() -> None:
    entities, facts = coke_on("desk", "study")
    p = problem([Frame(Action.BRING, object="coke", source="fridge")], two_rooms(entities, facts))
    assert p.instances["coke"] == ("coke_a1",)


def test_once_the_source_is_searched_the_known_instance_is_used() -> None:
    entities, facts = coke_on("desk", "study")
    world = two_rooms(entities, facts, searched=["fridge"])
    p = problem([Frame(Action.BRING, object="coke", source="fridge")], world)
    assert p.instances["coke"] == ("coke1",)


def test_a_vague_room_source_assumes_the_first_unsearched_place() -> None:
    world = two_rooms(searched=["kitchen_table"])
    p = problem([Frame(Action.BRING, object="coke", source="kitchen")], world)
    assert Assumed(fact("isPlaced", "coke_a1", "fridge")) in p.init


def test_with_no_source_the_guess_is_a_usual_place_not_yet_searched() -> None:
    p = problem([Frame(Action.BRING, object="coke")], two_rooms(searched=["kitchen_table"]))
    assert Assumed(fact("isPlaced", "coke_a1", "fridge")) in p.init
    assert p.new_assumptions[0].source is Source.GUESSED


def test_when_every_place_was_searched_nothing_is_assumed() -> None:
    world = two_rooms(searched=["kitchen_table", "fridge", "desk"])
    p = problem([Frame(Action.BRING, object="coke")], world)
    assert p.instances["coke"] == ()


def test_a_person_known_only_by_room_is_guessed_near_furniture_there() -> None:
    world = two_rooms([("mary", "female", "Mary")], assumptions=[fact("inRoom", "mary", "kitchen")])
    p = problem([Frame(Action.GIVE, object="coke", goal="mary")], world)
    assert Assumed(fact("isNear", "mary", "kitchen_table")) in p.init


def test_the_goal_row_counts_the_candidates() -> None:
    frame = Frame(
        Action.GIVE, object="coke", goal="jamie", modifiers=(Modifier(Attr.NUMBER, "coke", 2),)
    )
    p = problem([frame])
    (row,) = p.requirements
    assert row.count == 2
    assert row.candidates == {
        fact("isHeld", "coke_a1", "jamie"),
        fact("isHeld", "coke_a2", "jamie"),
    }
