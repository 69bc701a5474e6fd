"""Opportunities (paper section VI-B, scenario 4): is what was just seen a better way?

A newly seen thing that could serve the goal instead of the instance the plan will
fetch is weighed by planning as if that instance were unknown: the new plan wins if it
rests on fewer unconfirmed assumptions, or on as many and is shorter.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from asp.initial_state import Problem
from asp.result import PlanResult
from asp.run.bookkeeping import premise_count, without
from asp.run.monitor import Chance, believed_state, chances
from asp.run.report import Labels
from asp.run.task import Task
from kb.facts import Pred
from kb.snapshot import KnowledgeSnapshot

Solve = Callable[[Task, KnowledgeSnapshot], tuple[Problem, PlanResult, float]]


@dataclass(frozen=True)
class Weighed:
    """A chance and the plan it would give, against the rest of the current plan."""

    chance: Chance
    problem: Problem
    result: PlanResult
    seconds: float
    old: tuple[int, int]
    """(unconfirmed assumptions, steps) of the rest of the current plan."""
    new: tuple[int, int]

    @property
    def better(self) -> bool:
        return self.result.solved and self.new < self.old

    def reason(self, label: Labels) -> str:
        """Return why the new plan was taken, for the Replanned event, in plain words:
        "I'll take a beer on the cupboard I just saw rather than look for one, as I know
        where it is: 5 steps instead of 6" (as many steps: no count)."""
        instead = self.chance.instead_of
        entity = label.snapshot.entities.get(instead)
        other = "look for one" if entity is None or entity.assumed else _fetch(instead, label)
        seen = seen_words(self.chance.thing, label)
        why = ", as I know where it is" if self.new[0] < self.old[0] else ""
        steps = f": {self.new[1]} steps instead of {self.old[1]}"
        return f"I'll take {seen} I just saw rather than {other}{why}" + (
            steps if self.new[1] != self.old[1] else ""
        )


def seen_words(thing: str, label: Labels) -> str:
    """Return "a beer on the cupboard": a thing just seen, by its kind and its place; by
    what tells it apart from the others of its kind when it has some ("the big water on
    the fridge", never "some water" beside the medium one the robot passed by)."""
    place = _place_of(thing, label)
    entity = label.snapshot.entities.get(thing)
    named = label(thing)
    plain = entity is None or named == f"the {entity.type.replace('_', ' ')}"
    words = label.kind(thing) if plain else named
    return f"{words} on {label(place)}" if place is not None else words


def _fetch(thing: str, label: Labels) -> str:
    """Return "fetch the one on the dining table": the thing the plan would have used."""
    place = _place_of(thing, label)
    return f"fetch the one on {label(place)}" if place is not None else f"fetch {label(thing)}"


def _place_of(thing: str, label: Labels) -> str | None:
    """Return where ``thing`` was seen, else where it is assumed to be (an old sighting)."""
    for facts in (label.snapshot.believed_facts(), label.snapshot.assumed_facts()):
        places = sorted(
            str(f.args[1]) for f in facts if f.pred is Pred.IS_PLACED and f.args[0] == thing
        )
        if places:
            return places[0]
    return None


def first_chance(
    task: Task, snapshot: KnowledgeSnapshot, new_things: tuple[str, ...]
) -> Chance | None:
    """Return the first newly seen thing that could replace one the plan fetches."""
    if not new_things or not task.steps:
        return None
    type_of = snapshot.kinds()
    found = chances(
        new_things,
        task.steps,
        task.goal,
        task.instances,
        snapshot.types,
        type_of,
        believed_state(snapshot),
    )
    return found[0] if found else None


def weigh(chance: Chance, task: Task, snapshot: KnowledgeSnapshot, solve: Solve) -> Weighed:
    """Plan around the instance the chance would replace and compare the plans."""
    problem, result, seconds = solve(task, without(snapshot, chance.instead_of))
    old = (premise_count(task.steps, snapshot), len(task.steps))
    new = (premise_count(result.steps, snapshot), len(result.steps))
    return Weighed(chance, problem, result, seconds, old, new)
