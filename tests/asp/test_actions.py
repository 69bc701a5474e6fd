"""The action models of Table III: preconditions and effects, as pure operators."""

from __future__ import annotations

import pytest

from asp.actions import ACTIONS, ActionModel, ActionModelError, Assumed, Kind, Param, pat
from asp.encoding import domain_program, encoding_path
from kb.facts import Fact


def f(pred: str, *args: str) -> Fact:
    return Fact.of(pred, *args)


def test_move_to_needs_the_place_in_the_robots_room_and_not_being_there_already() -> None:
    op = ACTIONS["moveTo"].ground(("sofa", "living_room"))
    assert op.preconditions == {
        f("inRoom", "robot", "living_room"),
        f("inRoom", "sofa", "living_room"),
    }
    assert op.absent == {f("isNear", "robot", "sofa")}


def test_move_to_leaves_the_place_the_robot_was_near() -> None:
    state = frozenset(
        {f("inRoom", "robot", "r"), f("inRoom", "sofa", "r"), f("isNear", "robot", "bed")}
    )
    after = ACTIONS["moveTo"].ground(("sofa", "r")).apply(state)
    assert f("isNear", "robot", "sofa") in after
    assert f("isNear", "robot", "bed") not in after


def test_move_in_changes_the_robots_room_and_forgets_what_it_was_near() -> None:
    state = frozenset(
        {
            f("door", "d", "a", "b"),
            f("open", "d"),
            f("inRoom", "robot", "a"),
            f("isNear", "robot", "desk"),
        }
    )
    op = ACTIONS["moveIn"].ground(("b", "a", "d"))
    assert op.applicable(state)
    after = op.apply(state)
    assert f("inRoom", "robot", "b") in after
    assert not {f("inRoom", "robot", "a"), f("isNear", "robot", "desk")} & after


def test_move_in_needs_the_door_open() -> None:
    state = frozenset({f("door", "d", "a", "b"), f("inRoom", "robot", "a")})
    assert ACTIONS["moveIn"].ground(("b", "a", "d")).missing(state) == {f("open", "d")}


def test_pickup_puts_the_object_in_the_hand_and_out_of_the_room() -> None:
    state = frozenset(
        {
            f("empty", "hand"),
            f("graspable", "coke1"),
            f("isNear", "robot", "fridge"),
            f("isPlaced", "coke1", "fridge"),
            f("inRoom", "coke1", "kitchen"),
            f("inRoom", "robot", "kitchen"),
        }
    )
    op = ACTIONS["pickup"].ground(("coke1", "fridge", "hand"))
    assert op.applicable(state)
    added, deleted = op.effects(state)
    assert added == {f("isHeld", "coke1", "robot"), f("inHand", "coke1", "hand")}
    assert deleted == {
        f("empty", "hand"),
        f("isPlaced", "coke1", "fridge"),
        f("inRoom", "coke1", "kitchen"),
    }


def test_pickup_refuses_an_object_that_is_not_graspable() -> None:
    state = frozenset({f("empty", "hand"), f("isNear", "robot", "t"), f("isPlaced", "x", "t")})
    assert ACTIONS["pickup"].ground(("x", "t", "hand")).missing(state) == {f("graspable", "x")}


def test_putdown_places_the_object_in_the_robots_room() -> None:
    state = frozenset(
        {
            f("inHand", "cup1", "hand"),
            f("isHeld", "cup1", "robot"),
            f("isNear", "robot", "t"),
            f("placement", "t"),
            f("inRoom", "robot", "k"),
        }
    )
    after = ACTIONS["putdown"].ground(("cup1", "t", "hand")).apply(state)
    assert {f("isPlaced", "cup1", "t"), f("empty", "hand"), f("inRoom", "cup1", "k")} <= after
    assert not {f("inHand", "cup1", "hand"), f("isHeld", "cup1", "robot")} & after


def test_putdown_needs_a_placement() -> None:
    state = frozenset({f("inHand", "cup1", "hand"), f("isNear", "robot", "wardrobe")})
    assert ACTIONS["putdown"].ground(("cup1", "wardrobe", "hand")).missing(state) == {
        f("placement", "wardrobe")
    }


def test_find_person_turns_the_assumption_into_a_belief() -> None:
    state = frozenset(
        {
            Assumed(f("isNear", "mary", "sofa")),
            f("isNear", "robot", "sofa"),
            f("inRoom", "robot", "lr"),
        }
    )
    after = ACTIONS["findPerson"].ground(("mary", "sofa")).apply(state)
    assert {f("isNear", "mary", "sofa"), f("inRoom", "mary", "lr")} <= after
    assert Assumed(f("isNear", "mary", "sofa")) not in after


def test_find_obj_needs_an_assumption_where_the_robot_stands() -> None:
    op = ACTIONS["findObj"].ground(("coke_a1", "table"))
    assert op.preconditions == {
        Assumed(f("isPlaced", "coke_a1", "table")),
        f("isNear", "robot", "table"),
    }
    state = frozenset(op.preconditions | {f("inRoom", "robot", "k")})
    after = op.apply(state)
    assert {f("isPlaced", "coke_a1", "table"), f("inRoom", "coke_a1", "k")} <= after


def test_give_hands_the_object_over_and_empties_the_hand() -> None:
    state = frozenset(
        {f("inHand", "o", "hand"), f("isHeld", "o", "robot"), f("isNear", "robot", "mary")}
    )
    op = ACTIONS["give"].ground(("o", "mary", "hand"))
    assert op.applicable(state)
    assert op.apply(state) == {
        f("isHeld", "o", "mary"),
        f("empty", "hand"),
        f("isNear", "robot", "mary"),
    }


def test_open_door_binds_the_other_room_from_the_door_fact() -> None:
    rigid = [f("door", "d", "a", "b")]
    op = ACTIONS["openDoor"].ground(("d", "a"), rigid)
    assert f("door", "d", "a", "b") in op.preconditions
    assert op.absent == {f("open", "d")}
    assert op.add_effects == {f("open", "d")}


def test_open_door_of_a_room_it_does_not_join_cannot_be_grounded() -> None:
    with pytest.raises(ActionModelError):
        ACTIONS["openDoor"].ground(("d", "c"), [f("door", "d", "a", "b")])


def test_a_model_with_an_unbound_effect_variable_is_refused() -> None:
    with pytest.raises(ActionModelError, match="unbound"):
        ActionModel("bad", (Param("X", Kind.OBJECT),), add=(pat("isHeld", "X", "Y"),))


def test_the_committed_encoding_is_the_one_the_models_generate() -> None:
    assert encoding_path().read_text(encoding="utf-8") == domain_program()


def test_every_action_model_has_rules_in_the_encoding() -> None:
    program = domain_program()
    for model in ACTIONS.values():
        assert f"raction({model.name}(" in program
        for pattern in model.add:
            assert f":- occurs({model.name}(" in program or not model.pre
            assert str(pattern).replace("assume(", "assume(") in program
