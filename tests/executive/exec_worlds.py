"""Tiny hand-made houses for the executive tests: study, kitchen, dining room in a row."""

from __future__ import annotations

from kb.store import KnowledgeBase
from kb.world import parse_world
from kb.worldspec import WorldSpec

HOUSE = """\
name: row
speaker: jamie
seed: 1
house:
  rooms:
    - {id: study, x: [0, 4], y: [0, 4]}
    - {id: kitchen, x: [4, 8], y: [0, 4]}
    - {id: dining_room, x: [8, 12], y: [0, 4]}
  doors:
    - {id: door_sk, rooms: [study, kitchen], at: [4, 2], open: true}
    - {id: door_kd, rooms: [kitchen, dining_room], at: [8, 2], open: true}
DOORS  furniture:
    - {id: desk, type: desk, room: study, at: [1, 1], size: [1, 0.6, 0.7]}
    - {id: kitchen_table, type: table, room: kitchen, at: [6, 3], size: [1, 0.6, 0.7]}
    - {id: cupboard, type: cupboard, room: kitchen, at: [6, 0.5], size: [0.8, 0.5, 0.9]}
    - {id: dining_table, type: table, room: dining_room, at: [10, 2], size: [1, 0.6, 0.7]}
truth:
  robot: {room: study, near: desk}
  people:
    - {id: jamie, name: Jamie, gender: male, room: study, near: desk}
  objects:
TRUTH
knowledge:
  robot: {room: study, near: desk}
  people:
    - {id: jamie, name: Jamie, gender: male, room: study, near: desk}
  objects:
KNOWN
"""

NOTHING = "    []"


SIDE_DOOR = "    - {id: door_sk2, rooms: [study, kitchen], at: [4, 0.5], open: true}\n"
"""A second door between the study and the kitchen."""


def world(truth: str = NOTHING, known: str = NOTHING, doors: str = "") -> WorldSpec:
    """Return the row house with these object lines in truth and in knowledge."""
    text = HOUSE.replace("TRUTH", truth).replace("KNOWN", known).replace("DOORS", doors)
    return parse_world(text, source="row.yaml")


def kb_of(spec: WorldSpec) -> KnowledgeBase:
    return KnowledgeBase.from_world(spec)
