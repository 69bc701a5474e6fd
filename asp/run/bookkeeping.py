"""The executive's writes to the KB: adopting a plan, recording a step, tidying up.

Each function is one KB transaction, so a fault (a scripted one included) leaves the
KB as it was before the call: a step's effects and observations land together or not
at all. Those the task goes on from return the KB as it is after the write (a
snapshot): the executive keeps that value instead of reading the KB again.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType

from asp.actions import Assumed
from asp.initial_state import Problem
from asp.result import PlanResult, PlanStep
from asp.run.monitor import SENSING_ACTIONS
from asp.run.obstacles import block
from asp.run.steps import rename_step
from asp.run.whereabouts import Missed, lose_person
from kb.facts import Fact, Pred
from kb.history import Event
from kb.observations import Folded, fold, reconcile_holding
from kb.robot import Observation, SkillOutcome
from kb.snapshot import KnowledgeSnapshot, Source
from kb.store import KnowledgeBase

GRIPPER_ACTIONS = frozenset({"pickup", "putdown", "give"})
"""Actions that change what the gripper holds."""


@dataclass(frozen=True)
class Adopted:
    """A plan made ready to run: renamed steps and what it added to the KB."""

    steps: tuple[PlanStep, ...]
    names: Mapping[str, str]
    """Problem-only instance id -> the KB id it was registered under."""
    premises: tuple[tuple[Fact, Source], ...]
    """Assumptions new in the KB, with their source."""
    snapshot: KnowledgeSnapshot
    """The KB with the plan's instances and assumptions in it."""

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
    return Adopted(steps, names, tuple(premises), kb.snapshot())


@dataclass(frozen=True)
class Recorded:
    """What recording one step changed: the fold, places searched, things newly placed."""

    folded: Folded
    searched: tuple[str, ...]
    fresh: tuple[str, ...]
    """Objects believed somewhere now that were not before (candidates for chances)."""
    snapshot: KnowledgeSnapshot
    """The KB with the step recorded."""


def record_step(
    kb: KnowledgeBase,
    step: PlanStep,
    outcome: SkillOutcome,
    observations: Sequence[Observation],
    before: KnowledgeSnapshot,
) -> Recorded:
    """Record what was observed during a step and its own effects (if it succeeded).

    A sensing step's effects come only from perception; a findObj that failed makes
    its place searched and its assumption false. Raises KnowledgeBaseError, with
    nothing written, if the KB refuses any of it.
    """
    focus = tuple(a for a in step.args if a in before.entities and before.is_a(a, "object"))
    with kb.transaction():
        # What was seen during the step first, then what the action did at its end.
        folded = fold(kb, observations, focus=focus)
        latest = max(observations, key=lambda o: o.time) if observations else None
        if outcome.ok and step.action not in SENSING_ACTIONS:
            believe_effects(kb, step, latest.time if latest is not None else kb.now)
        # A grasp or hand-over that succeeded ends after the last look: trust the skill.
        trust_skill = outcome.ok and step.action in GRIPPER_ACTIONS
        if latest is not None and not trust_skill:
            gone = reconcile_holding(kb, latest)
            folded = folded.merge(Folded(gone=gone))
        searched = list(folded.searched)
        if step.action == "findObj" and not outcome.ok:
            give_up_place(kb, step.args[0], step.args[1])
            searched.append(step.args[1])
    placed = {f.args[0] for f in before.believed_facts() if f.pred is Pred.IS_PLACED}
    fresh = folded.new + tuple(s for s in folded.seen if s not in placed)
    return Recorded(
        folded, tuple(dict.fromkeys(searched)), tuple(dict.fromkeys(fresh)), kb.snapshot()
    )


def record_failure(
    kb: KnowledgeBase,
    before: KnowledgeSnapshot,
    now: KnowledgeSnapshot,
    time: float,
    *,
    missed: Missed | None = None,
    door: str | None = None,
) -> KnowledgeSnapshot:
    """Record what a failed step showed beyond its observations; return the KB after it.

    ``missed``: the person was not where believed (forget where, so the search starts
    over); ``door``: the robot could not pass it (a belief with its time, so later
    tasks plan round it too). ``before`` is the KB before the step, ``now`` after it
    was recorded; with nothing to record, ``now`` is returned as it is.
    """
    if missed is None and door is None:
        return now
    with kb.transaction():
        if missed is not None:
            lose_person(kb, missed, before, now)
        if door is not None:
            block(kb, door, time)
    return kb.snapshot()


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
    """Drop a task's unconfirmed assumptions and assumed instances, and the places it
    searched (they rule out guesses for that task only: the next request, planned
    before its task starts, may look there again); beliefs stay."""
    with kb.transaction():
        kb.clear_searched()
        for fact in assumptions:
            kb.drop_assumption(fact)
        for thing in minted:
            entity = kb.entity(thing)
            if entity is not None and entity.assumed:
                kb.remove_entity(thing)


def start_task(kb: KnowledgeBase, age: bool) -> KnowledgeSnapshot:
    """Start a task: no place searched yet, nothing left of a task cut off before its end;
    with ``age``, old sightings become assumptions. Return the KB the task starts from."""
    with kb.transaction():
        kb.clear_searched()
        drop_unfinished(kb)
        if age:
            age_beliefs(kb)
    return kb.snapshot()


TASK_SOURCES = frozenset({Source.GUESSED, Source.GOAL})
"""The sources of the assumptions a task makes for itself; ``forget`` drops them at its end."""


def drop_unfinished(kb: KnowledgeBase) -> tuple[Fact, ...]:
    """Drop what a task that never ended (the process was killed) assumed for itself.

    A task's guesses and the assumptions its command implied live for that task only;
    one still there when a task starts was left by a task cut off before ``forget``
    ran, and so is an assumed instance left with no assumption. The KB's history tells
    them from a world file's own assumptions, which are seeded, never logged as made.
    Return the assumptions dropped.
    """
    with kb.transaction():
        candidates = {a.fact for a in kb.assumptions() if a.source in TASK_SOURCES}
        stale = sorted(_made_by_a_task(kb, candidates)) if candidates else []
        for fact in stale:
            kb.drop_assumption(fact)
        left = {a.fact.args[0] for a in kb.assumptions()}
        for thing in sorted({str(f.args[0]) for f in stale}):
            entity = kb.entity(thing)
            if entity is not None and entity.assumed and thing not in left:
                kb.remove_entity(thing)
    return tuple(stale)


def _made_by_a_task(kb: KnowledgeBase, candidates: set[Fact]) -> set[Fact]:
    """Return the ``candidates`` a task assumed since the KB was last seeded.

    The history is read from its newest end, a longer stretch each time, only as far
    as needed: a killed task's assumptions are among the latest entries.
    """
    pending, made, limit = set(candidates), set[Fact](), 256
    while True:
        entries = kb.history(limit)
        for entry in reversed(entries):
            if entry.event is Event.SEEDED:
                return made  # what is still pending came with the world file
            if entry.event is Event.ASSUMED and entry.fact in pending:
                made.add(entry.fact)
                pending.discard(entry.fact)
        if not pending or len(entries) < limit:
            return made
        limit *= 4


def age_beliefs(kb: KnowledgeBase, time: float | None = None) -> tuple[Fact, ...]:
    """Turn where objects were seen in earlier tasks into HISTORY assumptions.

    Things move between tasks: the robot looks again before it relies on an old
    sighting (paper: assumptions come from speech or from historical observations).
    Only objects on furniture age; people, the house and the robot's own grip do not.
    Return the facts aged.
    """
    snapshot = kb.snapshot()
    aged = tuple(
        sorted(
            f
            for f in snapshot.believed_facts()
            if f.pred is Pred.IS_PLACED and snapshot.is_a(str(f.args[0]), "object")
        )
    )
    with kb.transaction():
        when = kb.now if time is None else time
        for fact in aged:
            kb.retract(fact, when)
            kb.assume(fact, Source.HISTORY, when)
    return aged


def without(snapshot: KnowledgeSnapshot, *things: str) -> KnowledgeSnapshot:
    """Return ``snapshot`` as if ``things`` were unknown (to plan around them)."""
    if not things:
        return snapshot
    gone = set(things)
    return KnowledgeSnapshot(
        types=snapshot.types,
        entities=MappingProxyType({k: e for k, e in snapshot.entities.items() if k not in gone}),
        beliefs=frozenset(b for b in snapshot.beliefs if not gone & set(map(str, b.fact.args))),
        assumptions=frozenset(
            a for a in snapshot.assumptions if not gone & set(map(str, a.fact.args))
        ),
        speaker=snapshot.speaker,
        searched=snapshot.searched,
    )


def premise_count(steps: Iterable[PlanStep], snapshot: KnowledgeSnapshot) -> int:
    """Return how many distinct assumptions the steps rest on that are not yet seen."""
    believed = snapshot.believed_facts()
    return len(
        {
            a
            for s in steps
            for a in s.preconditions
            if isinstance(a, Assumed) and a.fact not in believed
        }
    )
