"""Doors the robot found it could not pass, remembered across tasks (issue 14).

A door found blocked is a belief with its time (``blocked(D)``), not a note of one
task: the next task plans round it while there is another way (with none, it tries
the door again: the obstacle may be gone), and passing through the door forgets it.
"""

from __future__ import annotations

from asp.result import PlanStep
from kb.facts import Fact, Pred
from kb.snapshot import KnowledgeSnapshot
from kb.store import KnowledgeBase


def blocked_doors(snapshot: KnowledgeSnapshot) -> set[str]:
    """Return the doors believed blocked."""
    return {str(b.fact.args[0]) for b in snapshot.beliefs if b.fact.pred is Pred.BLOCKED}


def passed(kb: KnowledgeBase, step: PlanStep, time: float) -> None:
    """Forget that a door is blocked once the robot went through it."""
    if step.action == "moveIn" and len(step.args) == 3:
        kb.retract(Fact(Pred.BLOCKED, (str(step.args[2]),)), time)
