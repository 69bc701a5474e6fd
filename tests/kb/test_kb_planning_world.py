"""A world for planning alone: rooms, doors and furniture named, not placed (issue 13)."""

from __future__ import annotations

import pytest

from asp.planner import Planner
from asp.request import plan_frames
from kb.frames import Action, Frame
from kb.store import KnowledgeBase
from kb.world import WorldError, parse_world

FLAT = """\
name: flat
speaker: ann
house:
  rooms:
    - {id: hall}
    - {id: kitchen}
    - {id: den}
  doors:
    - {id: hall_kitchen, rooms: [hall, kitchen]}
    - {id: kitchen_den, rooms: [kitchen, den], open: false}
  furniture:
    - {id: shelf, type: shelf, room: hall}
    - {id: counter, type: counter, room: kitchen}
    - {id: desk, type: desk, room: den}
knowledge:
  robot: {room: hall, near: shelf}
  people:
    - {id: ann, name: Ann, gender: female, near: desk}
  objects:
    - {id: cup1, type: cup, on: counter}
"""


def test_a_world_without_shapes_is_read_for_planning() -> None:
    world = parse_world(FLAT, source="flat.yaml")
    assert not world.geometry
    assert [d.open for d in world.doors] == [True, False]


def test_the_planner_plans_in_it_through_a_door_it_opens() -> None:
    with KnowledgeBase.from_world(parse_world(FLAT, source="flat.yaml")) as kb:
        result = plan_frames([Frame(Action.BRING, object="cup")], kb.snapshot(), Planner())
    assert result.solved
    assert "openDoor" in [s.action for s in result.steps]


def test_rooms_must_all_have_shapes_or_none() -> None:
    mixed = FLAT.replace("- {id: den}", "- {id: den, x: [0, 1], y: [0, 1]}")
    with pytest.raises(WorldError, match="every room x and y, or none"):
        parse_world(mixed, source="flat.yaml")


def test_a_truth_in_a_world_for_planning_alone_is_refused() -> None:
    with pytest.raises(WorldError, match="leave 'truth' out"):
        parse_world(FLAT + "truth:\n  robot: {room: hall, near: shelf}\n", source="flat.yaml")


def test_a_door_place_needs_shapes() -> None:
    placed = FLAT.replace("rooms: [hall, kitchen]}", "rooms: [hall, kitchen], at: [1, 1]}")
    with pytest.raises(WorldError, match="at"):
        parse_world(placed, source="flat.yaml")
