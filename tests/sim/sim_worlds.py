"""Tiny hand-made houses for the sim tests: a study and a kitchen joined by one door."""

from __future__ import annotations

from collections.abc import Callable

from kb.world import parse_world
from kb.worldspec import WorldSpec
from sim.engine import Sim

MakeSim = Callable[..., Sim]
"""The make_sim fixture (conftest.py): make_sim(world, events=(), **Sim options) -> Sim."""

HOUSE = """\
name: two_rooms
speaker: jamie
seed: 3
house:
  rooms:
    - {id: study, x: [0, 4], y: [0, 4]}
    - {id: kitchen, x: [4, 8], y: [0, 4]}
  doors:
    - {id: door_sk, rooms: [study, kitchen], at: [4, 2], open: DOOR_OPEN}
  furniture:
    - {id: desk, type: desk, room: study, at: [1.0, 0.5], size: [1.2, 0.6, 0.75]}
    - {id: kitchen_table, type: table, room: kitchen, at: [6, 2.6], size: [1.2, 0.8, 0.75]}
    - {id: cupboard, type: cupboard, room: kitchen, at: [6.5, 0.3], size: [0.8, 0.5, 0.9]}
truth:
  robot: {room: study, near: desk}
  people:
    - {id: jamie, name: Jamie, gender: male, room: study, near: desk}
PEOPLE
  objects:
OBJECTS
knowledge:
  robot: {room: study, near: desk}
  people:
    - {id: jamie, name: Jamie, gender: male}
"""

MARY = "    - {id: mary, name: Mary, gender: female, room: kitchen, near: kitchen_table}"
CUP = "    - {id: cup1, type: cup, on: kitchen_table, colour: white, size: medium}"
COKE = "    - {id: coke1, type: coke, on: cupboard, colour: red, size: small}"
BOWL = "    - {id: bowl1, type: bowl, on: desk, colour: blue, size: medium}"
BOOK = "    - {id: marys_book, type: book, on: desk, colour: green, size: small, label: marys_book}"
APPLES = (
    "    - {id: apple1, type: apple, on: kitchen_table, colour: red, size: small}\n"
    "    - {id: apple2, type: apple, on: kitchen_table, colour: red, size: big}"
)


def world(*objects: str, people: tuple[str, ...] = (), door_open: bool = True) -> WorldSpec:
    """Return the two-room house (Jamie at the desk) with these objects and more people."""
    text = (
        HOUSE.replace("DOOR_OPEN", "true" if door_open else "false")
        .replace("PEOPLE\n", "".join(p + "\n" for p in people))
        .replace("OBJECTS", "\n".join(objects) if objects else "    []")
    )
    return parse_world(text, source="<sim test world>")
