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


def block(kb: KnowledgeBase, door: str, time: float) -> None:
    """Believe, from ``time`` on, that the robot cannot pass ``door``."""
    kb.believe(Fact(Pred.BLOCKED, (door,)), time)


def passed(
    kb: KnowledgeBase, step: PlanStep, time: float, now: KnowledgeSnapshot
) -> KnowledgeSnapshot:
    """Forget that a door is blocked once the robot went through it.

    ``now`` is the KB before; return the KB after (``now`` itself if nothing changed).
    """
    if step.action != "moveIn" or len(step.args) != 3:
        return now
    if kb.retract(Fact(Pred.BLOCKED, (str(step.args[2]),)), time):
        return kb.snapshot()
    return now
