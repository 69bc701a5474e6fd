"""What a skill is: a function that runs one plan action on the simulator.

The engine runs whichever skills it is handed (sim/skills.py holds the table of the
paper's actions, given by whoever builds the engine); this is all the two sides share,
so the engine never imports the skills that drive it.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING

from kb.robot import SkillStatus, Step

if TYPE_CHECKING:  # a skill drives the engine; the engine imports only this module
    from sim.engine import Sim

Skill = Callable[["Sim", Step], tuple[SkillStatus, str]]
"""Run ``step`` on the simulator; return how it ended and why, for a person."""

SkillTable = Mapping[str, Skill]
"""Plan action name -> the skill that runs it."""
