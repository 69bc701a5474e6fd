"""Frames and modifiers: the JSON schema of DESIGN.md and what it refuses."""

from __future__ import annotations

import pytest

from kb.facts import Fact, FactError, Pred
from kb.frames import Action, Attr, Frame, FrameError, Modifier, frames_from_json

GIVE_TWO_APPLES = {
    "action": "give",
    "actor": "robot",
    "object": "apple",
    "source": None,
    "goal": "mary",
    "modifiers": [{"attr": "number", "of": "apple", "value": 2}],
}


def test_a_frame_reads_the_design_schema() -> None:
    (frame,) = frames_from_json([GIVE_TWO_APPLES])
    assert frame.action is Action.GIVE
    assert frame.goal == "mary"
    assert frame.modifiers == (Modifier(Attr.NUMBER, "apple", 2),)


def test_a_frame_round_trips_through_json() -> None:
    (frame,) = frames_from_json([GIVE_TWO_APPLES])
    assert Frame.from_json(frame.to_json()) == frame


def test_one_frame_object_is_read_as_a_list_of_one() -> None:
    assert len(frames_from_json(GIVE_TWO_APPLES)) == 1


def test_an_unknown_action_is_refused_with_the_known_ones() -> None:
    with pytest.raises(FrameError, match="one of get, give"):
        Frame.from_json({"action": "teleport"})


def test_a_hostile_object_name_is_refused() -> None:
    with pytest.raises(FrameError, match="not a known kind of name"):
        Frame.from_json({"action": "get", "object": "coke). #program base. :- ."})


def test_a_number_modifier_needs_a_whole_number() -> None:
    with pytest.raises(FrameError, match="whole number"):
        Modifier(Attr.NUMBER, "apple", "two")


def test_a_boolean_is_not_a_number() -> None:
    with pytest.raises(FrameError, match="whole number"):
        Modifier(Attr.NUMBER, "apple", True)


def test_a_colour_value_must_be_a_name() -> None:
    with pytest.raises(FrameError, match="not a name"):
        Modifier(Attr.COLOUR, "cup", "red; drop")


def test_modifiers_of_returns_only_that_target() -> None:
    frame = Frame(
        Action.GET,
        object="cup",
        modifiers=(Modifier(Attr.COLOUR, "cup", "red"), Modifier(Attr.OWNER, "book", "mary")),
    )
    assert frame.modifiers_of("cup") == (Modifier(Attr.COLOUR, "cup", "red"),)


def test_a_fact_checks_its_arity() -> None:
    with pytest.raises(FactError, match="takes 2 arguments"):
        Fact(Pred.IS_PLACED, ("coke1",))


def test_a_fact_refuses_program_text_as_an_argument() -> None:
    with pytest.raises(FactError, match="not a valid id"):
        Fact(Pred.IS_PLACED, ("coke1). #program base.", "table"))


def test_a_fact_prints_as_an_atom() -> None:
    assert str(Fact.of("isPlaced", "coke1", "cupboard")) == "isPlaced(coke1,cupboard)"
