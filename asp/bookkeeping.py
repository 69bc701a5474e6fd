"""The executive's writes to the KB: adopting a plan, recording a step, tidying up.

Each function is one KB transaction, so a fault (a scripted one included) leaves the
KB as it was before the call: a step's effects and observations land together or not
at all.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

from asp.actions import Assumed
from asp.initial_state import Problem
from asp.monitor import SENSING_ACTIONS
from asp.observations import Folded, fold
from asp.result import PlanResult, PlanStep
from asp.steps import rename_step
from kb.facts import Fact, Pred
from kb.robot import Observation, SkillOutcome
from kb.snapshot import KnowledgeSnapshot, Source
from kb.store import KnowledgeBase


@dataclass(frozen=True)
class Adopted:
    """A plan made ready to run: renamed steps and what it added to the KB."""

    steps: tuple[PlanStep, ...]
    names: Mapping[str, str]
    """Problem-only instance id -> the KB id it was registered under."""
    premises: tuple[tuple[Fact, Source], ...]
    """Assumptions new in the KB, with their source."""

    def instance_ids(self, problem: Problem) -> dict[str, tuple[str, ...]]:
        """Return the problem's wanted key -> instance ids, renamed to KB ids."""
        return {k: tuple(self.names.get(i, i) for i in ids) for k, ids in problem.instances.items()}


def renamed(fact: Fact, names: Mapping[str, str]) -> Fact:
    """Return ``fact`` with the plan's assumed instances renamed to their KB ids."""
    return Fact(fact.pred, tuple(names.get(a, a) if isinstance(a, str) else a for a in fact.args))


def adopt(kb: KnowledgeBase, problem: Problem, result: PlanResult) -> Adopted:
    """Register the plan's assumed instances (with their facts) and assumptions in ``kb``."""
    names: dict[str, str] = {}
    now = kb.now
    premises: list[tuple[Fact, Source]] = []
    with kb.transaction():
        for entity in problem.assumed:
            names[entity.id] = kb.add_entity(
                entity.type, id_hint=entity.type, assumed=True, time=now
            ).id
        for atom in sorted(problem.init, key=str):
            if isinstance(atom, Fact) and atom.args and atom.args[0] in names:
                kb.believe(renamed(atom, names), now)
        for assumption in result.assumptions:
            fact = renamed(assumption.fact, names)
            if kb.is_assumed(fact) or kb.holds(fact):
                continue
            kb.assume(fact, assumption.source, now)
            premises.append((fact, assumption.source))
    steps = tuple(rename_step(s, names) for s in result.steps)
    return Adopted(steps, names, tuple(premises))


@dataclass(frozen=True)
class Recorded:
    """What recording one step changed: the fold, places searched, things newly placed."""

    folded: Folded
    searched: tuple[str, ...]
    fresh: tuple[str, ...]
    """Objects believed somewhere now that were not before (candidates for chances)."""


def record_step(
    kb: KnowledgeBase,
    step: PlanStep,
    outcome: SkillOutcome,
    observations: Sequence[Observation],
    before: KnowledgeSnapshot,
) -> Recorded:
    """Record a step's own effects (if it succeeded) and what was observed, in one go.

    A sensing step's effects come only from perception; a findObj that failed makes
    its place searched and its assumption false. Raises KnowledgeBaseError, with
    nothing written, if the KB refuses any of it.
    """
    focus = tuple(a for a in step.args if a in before.entities and before.is_a(a, "object"))
    with kb.transaction():
        if outcome.ok and step.action not in SENSING_ACTIONS:
            believe_effects(kb, step, observations[-1].time if observations else kb.now)
        folded = fold(kb, observations, focus=focus)
        searched = list(folded.searched)
        if step.action == "findObj" and not outcome.ok:
            give_up_place(kb, step.args[0], step.args[1])
            searched.append(step.args[1])
    placed = {f.args[0] for f in before.believed_facts() if f.pred is Pred.IS_PLACED}
    fresh = folded.new + tuple(s for s in folded.seen if s not in placed)
    return Recorded(folded, tuple(dict.fromkeys(searched)), tuple(dict.fromkeys(fresh)))


def believe_effects(kb: KnowledgeBase, step: PlanStep, when: float) -> None:
    """The robot knows what its own successful action did (observations may overrule)."""
    for atom in sorted(step.delete, key=str):
        if isinstance(atom, Assumed):
            kb.drop_assumption(atom.fact, when)
        else:
            kb.retract(atom, when)
    for atom in sorted(step.add, key=str):
        if isinstance(atom, Fact):
            kb.believe(atom, when)


def give_up_place(kb: KnowledgeBase, thing: str, place: str) -> None:
    """Nothing was found at ``place``: it is searched, and ``thing`` is not there."""
    with kb.transaction():
        kb.drop_assumption(Fact(Pred.IS_PLACED, (thing, place)))
        kb.mark_searched(place)
        entity = kb.entity(thing)
        if entity is not None and entity.assumed:
            kb.remove_entity(thing)


def forget(kb: KnowledgeBase, assumptions: Iterable[Fact], minted: Iterable[str]) -> None:
    """Drop a task's unconfirmed assumptions and assumed instances; beliefs stay."""
    with kb.transaction():
        for fact in assumptions:
            kb.drop_assumption(fact)
        for thing in minted:
            entity = kb.entity(thing)
            if entity is not None and entity.assumed:
                kb.remove_entity(thing)
