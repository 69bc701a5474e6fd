"""The monitor: does the rest of the plan still fit what the robot believes?

Pure functions over facts (paper section VI-B): no clingo, no robot, no KB. A state is
the believed facts plus ``Assumed`` atoms for the assumptions, as in a plan. Rigid facts
(doors, graspable, colours) were checked when the plan was grounded and are not
checked again. Three findings: a precondition of the current or of a later step that no
longer holds and that no earlier remaining step brings about; an expected effect of a
step that did not happen; and an opportunity, a newly seen thing that could serve the
goal instead of the instance the plan will fetch.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Protocol

from asp.actions import ROBOT, Assumed, Atom, State, fact_of, is_rigid
from asp.goals import Condition, Goal, Wanted
from asp.run.events import ConflictKind
from kb.facts import Fact, Pred
from kb.snapshot import KnowledgeSnapshot
from kb.types import TypeHierarchy

SENSING_ACTIONS = frozenset({"findObj", "findPerson"})
"""Actions whose effects only perception can establish."""

PICKUP = "pickup"


class StepFacts(Protocol):
    """What the monitor needs of a plan step (asp.result.PlanStep has it)."""

    @property
    def action(self) -> str: ...
    @property
    def args(self) -> tuple[str, ...]: ...
    @property
    def preconditions(self) -> frozenset[Atom]: ...
    @property
    def absent(self) -> frozenset[Atom]: ...
    @property
    def add(self) -> frozenset[Atom]: ...
    @property
    def delete(self) -> frozenset[Atom]: ...


@dataclass(frozen=True)
class Violation:
    """Step ``index`` of the remaining steps (0: the next one) no longer fits."""

    index: int
    kind: ConflictKind
    atoms: tuple[Atom, ...]

    def __post_init__(self) -> None:
        if self.index < 0:
            raise ValueError("a step index is at least 0")
        if not self.atoms:
            raise ValueError("a violation names at least one atom")

    @property
    def later(self) -> bool:
        """Return True if the step is not the next one: caught before the robot gets there."""
        return self.index > 0


@dataclass(frozen=True)
class Chance:
    """``thing`` could serve the wanted ``key`` that the plan serves with ``instead_of``."""

    thing: str
    key: str
    instead_of: str


def believed_state(snapshot: KnowledgeSnapshot) -> State:
    """Return the snapshot as a plan state: beliefs, and assumptions as Assumed atoms."""
    atoms: set[Atom] = set(snapshot.believed_facts())
    atoms.update(Assumed(fact) for fact in snapshot.assumed_facts())
    return frozenset(atoms)


def _sorted(atoms: Iterable[Atom]) -> tuple[Atom, ...]:
    return tuple(sorted(atoms, key=str))


def unmet(state: State, step: StepFacts) -> tuple[Atom, ...]:
    """Return the fluent preconditions missing in ``state`` and the absent facts present.

    An assumption that was seen to be true meanwhile counts as met: looking for a thing
    already seen is redundant, not wrong.
    """
    missing = {
        a
        for a in step.preconditions
        if not is_rigid(a) and a not in state and not _seen_already(a, state)
    }
    missing |= step.absent & state
    return _sorted(missing)


def _seen_already(atom: Atom, state: State) -> bool:
    """Return True for an assumption that has since been seen to be true."""
    return isinstance(atom, Assumed) and atom.fact in state


def violations(state: State, steps: Sequence[StepFacts]) -> tuple[Violation, ...]:
    """Return every remaining step whose preconditions fail, given the steps before it.

    The steps are applied in order as planned, even past a failing one, so a later
    step is blamed only for what no earlier remaining step brings about. Empty when
    the plan still fits.
    """
    found: list[Violation] = []
    current = state
    for index, step in enumerate(steps):
        missing = unmet(current, step)
        if missing:
            found.append(Violation(index, ConflictKind.PRECONDITION, missing))
        current = (current - step.delete) | step.add
    return tuple(found)


def missing_effects(state: State, step: StepFacts) -> tuple[Atom, ...]:
    """Return the effects of ``step`` not seen in ``state``: adds missing, deletes present."""
    missing = {a for a in step.add if not is_rigid(a) and a not in state}
    missing |= {a for a in step.delete if a in state}
    return _sorted(missing)


def effect_violation(state: State, step: StepFacts) -> Violation | None:
    """Return the effect violation of the step just executed, or None if all happened."""
    missing = missing_effects(state, step)
    return Violation(0, ConflictKind.EFFECT, missing) if missing else None


def chances(
    new_things: Iterable[str],
    steps: Sequence[StepFacts],
    goal: Goal,
    instances: Mapping[str, tuple[str, ...]],
    types: TypeHierarchy,
    type_of: Mapping[str, str],
    state: State,
) -> tuple[Chance, ...]:
    """Return the newly seen things that could replace an instance the plan will pick up.

    A thing qualifies when its type is the wanted type or below it, it meets the
    wanted constraints in ``state``, nobody holds it, the plan does not already use it,
    and the plan's instance is not believed at the same place (no gain there). Empty
    when the plan picks nothing up or nothing new fits.
    """
    planned = [s.args[0] for s in steps if s.action == PICKUP and s.args]
    used = set(planned)
    found: list[Chance] = []
    for thing in sorted(set(new_things) - used):
        if thing not in type_of or _held(thing, state):
            continue
        for instead_of in planned:
            key = _key_of(instead_of, instances)
            if key is None or _same_place(thing, instead_of, state):
                continue
            wanted = goal.wanted_by_key(key)
            if _serves(thing, wanted, types, type_of, state):
                found.append(Chance(thing, key, instead_of))
                break
    return tuple(found)


def _key_of(thing: str, instances: Mapping[str, tuple[str, ...]]) -> str | None:
    return next((key for key, ids in sorted(instances.items()) if thing in ids), None)


def _same_place(thing: str, other: str, state: State) -> bool:
    """Return True if both are believed (not assumed) on the same furniture."""
    places = {
        a.args[1]
        for a in state
        if isinstance(a, Fact) and a.pred is Pred.IS_PLACED and a.args[0] == other
    }
    return any(Fact(Pred.IS_PLACED, (thing, p)) in state for p in places)


def _held(thing: str, state: State) -> bool:
    return any(fact_of(a).pred is Pred.IS_HELD and fact_of(a).args[0] == thing for a in state)


def _serves(
    thing: str,
    wanted: Wanted,
    types: TypeHierarchy,
    type_of: Mapping[str, str],
    state: State,
) -> bool:
    if wanted.entity is not None:
        return False
    kind = type_of[thing]
    if kind not in types or wanted.type not in types or not types.is_a(kind, wanted.type):
        return False
    return all(Fact(pred, (thing, value)) in state for pred, value in wanted.constraints)


def goal_holds(goal: Goal, snapshot: KnowledgeSnapshot, excluded: Iterable[str] = ()) -> bool:
    """Return True if every goal condition holds of enough things the robot believes,
    and no waypoint is left to pass.

    Things in ``excluded`` do not count (they met the condition before the task began).
    """
    if goal.waypoints:
        return False  # still to pass on its way, wherever it stands now
    believed = snapshot.believed_facts()
    skip = frozenset(excluded)
    return all(
        len(_meeting(goal, c, snapshot, believed) - skip) >= goal.wanted_by_key(c.subject).count
        for c in goal.conditions
    )


def met_conditions(
    goal: Goal, snapshot: KnowledgeSnapshot, excluded: Iterable[str] = ()
) -> tuple[str, ...]:
    """Return the subjects of the conditions that hold of enough things the robot
    believes, less ``excluded`` (those met before the task began)."""
    believed = snapshot.believed_facts()
    skip = frozenset(excluded)
    return tuple(
        c.subject for c in goal.conditions
        if len(_meeting(goal, c, snapshot, believed) - skip) >= goal.wanted_by_key(c.subject).count
    )


def meeting(
    goal: Goal, condition: Condition, snapshot: KnowledgeSnapshot, excluded: Iterable[str] = ()
) -> tuple[str, ...]:
    """Return the things the robot believes the condition holds of, less ``excluded``."""
    found = _meeting(goal, condition, snapshot, snapshot.believed_facts()) - set(excluded)
    return tuple(sorted(found))


def already_done(goal: Goal, snapshot: KnowledgeSnapshot) -> frozenset[str]:
    """Return the things that meet a condition on "a coke" before any step is taken.

    "Bring me a coke" asks for one more coke, whatever Jamie holds already. A named
    thing ("bring me Mary's book") is not counted here, and neither is "the red book"
    when every red book the robot knows of meets the condition already: that is the
    book meant, and its goal is met (nothing to do). "The cup" while Jamie holds one
    and another is free means the free one, so Jamie's is counted as for "a cup".
    """
    believed = snapshot.believed_facts()
    found: set[str] = set()
    for condition in goal.conditions:
        wanted = goal.wanted_by_key(condition.subject)
        if wanted.entity is not None:
            continue
        meeting = _meeting(goal, condition, snapshot, believed)
        if wanted.definite and not _another_meant(wanted, meeting, snapshot, believed):
            continue
        found |= meeting
    return frozenset(found)


def _another_meant(
    wanted: Wanted, meeting: set[str], snapshot: KnowledgeSnapshot, believed: frozenset[Fact]
) -> bool:
    """Return True if a known thing that fits ``wanted`` and meets nothing yet is free to
    be the one meant: in nobody's hands (what a person holds is theirs)."""
    held = {
        str(f.args[0]) for f in believed if f.pred is Pred.IS_HELD and str(f.args[1]) != ROBOT
    }
    return any(
        thing not in meeting and thing not in held
        for thing in _fitting(wanted, snapshot, believed)
    )


def _meeting(
    goal: Goal, condition: Condition, snapshot: KnowledgeSnapshot, believed: frozenset[Fact]
) -> set[str]:
    """Return the things of the condition's subject for which it holds."""
    wanted = goal.wanted_by_key(condition.subject)
    things = [wanted.entity] if wanted.entity is not None else _fitting(wanted, snapshot, believed)
    return {
        thing
        for thing in things
        if any(
            f.pred is condition.pred
            and f.args[0] == thing
            and (condition.target is None or f.args[1] == condition.target)
            and (
                condition.within is None
                or Fact(Pred.IN_ROOM, (f.args[1], condition.within)) in believed
            )
            for f in believed
        )
    }


def _fitting(wanted: Wanted, snapshot: KnowledgeSnapshot, believed: frozenset[Fact]) -> list[str]:
    """Return the things of the wanted type believed to have every quality asked."""
    return [
        e.id
        for e in snapshot.of_type(wanted.type)
        if all(Fact(p, (e.id, v)) in believed for p, v in wanted.constraints)
    ]
