"""The skill registry: one skill per plan action (paper Table III), by action name."""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

from sim.engine import Skill
from sim.skills_arm import give, pickup, putdown
from sim.skills_look import find_obj, find_person
from sim.skills_nav import move_in, move_to, open_door

SKILLS: Mapping[str, Skill] = MappingProxyType(
    {
        "moveTo": move_to,
        "moveIn": move_in,
        "openDoor": open_door,
        "pickup": pickup,
        "putdown": putdown,
        "give": give,
        "findObj": find_obj,
        "findPerson": find_person,
    }
)
