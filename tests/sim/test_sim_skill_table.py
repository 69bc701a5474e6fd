"""The engine runs the skills it is handed, and knows no others (sim/skill_api.py)."""

from __future__ import annotations

import ast
from pathlib import Path

from sim_worlds import world

from kb.robot import SkillStatus, Step
from sim.engine import Sim

TO_KITCHEN = Step("moveIn", ("kitchen", "study", "door_sk"))


def test_a_step_runs_the_skill_of_the_table_handed_to_the_engine() -> None:
    ran: list[Step] = []

    def pretend(sim: Sim, step: Step) -> tuple[SkillStatus, str]:
        ran.append(step)
        return SkillStatus.SUCCEEDED, ""

    sim = Sim(world(), skills={"moveIn": pretend})
    try:
        outcome = sim.execute(TO_KITCHEN, timeout_s=60)
    finally:
        sim.close()
    assert outcome.status is SkillStatus.SUCCEEDED and ran == [TO_KITCHEN]
    assert sim.room == "study"  # the pretend skill drove nowhere


def test_an_action_missing_from_the_table_is_refused() -> None:
    sim = Sim(world(), skills={})
    try:
        outcome = sim.execute(TO_KITCHEN, timeout_s=60)
    finally:
        sim.close()
    assert outcome.status is SkillStatus.REFUSED and "no skill" in outcome.reason


def test_the_engine_never_imports_the_skills() -> None:
    source = Path(__file__).resolve().parents[2] / "sim" / "engine.py"
    tree = ast.parse(source.read_text(encoding="utf-8"))
    imported = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module}
    imported |= {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    assert not {m for m in imported if m.startswith("sim.skills")}, imported
