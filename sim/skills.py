"""The skill registry: one skill per plan action (paper Table III), by action name.

Whoever builds the engine hands it this table (sim/robot.py, sim/process.py).
"""

from __future__ import annotations

from types import MappingProxyType

from sim.skill_api import SkillTable
from sim.skills_arm import give, pickup, putdown
from sim.skills_look import find_obj, find_person
from sim.skills_nav import move_in, move_to, open_door

SKILLS: SkillTable = MappingProxyType(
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
