"""The executive's words: what it is doing now, why it replanned, what proved false.

Functions from the task state and a snapshot to text, Conflict events and the frozen
``Now`` that ``Executive.explain`` reads from another thread.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from asp.actions import Assumed, Atom, fact_of
from asp.held_by_others import held_by_others
from asp.run.events import Conflict
from asp.run.monitor import Violation
from asp.run.report import Label, Labels, assumption_text, goal_text, join, nothing_found_text
from asp.run.report import step_text as _step_text
from asp.run.task import Task
from kb.facts import Pred
from kb.snapshot import KnowledgeSnapshot


@dataclass(frozen=True)
class Now:
    """What the executive is doing: the step, its place in the plan, goal, premises."""

    step: str | None = None
    position: tuple[int, int] = (0, 0)
    goal: str = ""
    assumptions: tuple[str, ...] = field(default_factory=tuple)
    working: bool = False
    """A task is handed over (its goal may not be known yet): not idle."""


def now_of(task: Task, snapshot: KnowledgeSnapshot) -> Now:
    """Return what the task is about to do next, in words (no step: idle)."""
    label = Labels(snapshot)
    if not task.goal_words:
        task.goal_words = goal_text(task.goal, label)
    if not task.steps:
        return Now(goal=task.goal_words, working=True)
    step = task.steps[0]
    return Now(
        step=_step_text(step.action, step.args, label),
        position=(task.offset + 1, task.plan_length),
        goal=task.goal_words,
        assumptions=task.premises(snapshot, label),
        working=True,
    )


def not_so(atom: Atom, label: Label) -> str:
    """Return a fact or assumption denied in words ("the coke is not on the table")."""
    text = assumption_text(fact_of(atom), label)
    for verb in (" is ", " are "):
        if verb in text:
            return text.replace(verb, f"{verb}not ", 1)
    return f"not {text}"


def search_miss(task: Task, found: Sequence[Violation], label: Label) -> str | None:
    """Return "the unicorn is not on the kitchen table" when the only conflict is that
    a step was to look where a thing was only assumed, and it is not there (seen there
    or from afar): a search going on, not a plan gone wrong (said in one line with
    where next)."""
    if len(found) != 1 or found[0].index >= len(task.steps):
        return None
    violation, step = found[0], task.steps[found[0].index]
    looks = step.action in ("findObj", "findPerson")
    where = all(
        isinstance(a, Assumed) and fact_of(a).pred in (Pred.IS_PLACED, Pred.IS_NEAR)
        for a in violation.atoms
    )
    return join([miss_text(a, label) for a in violation.atoms]) if looks and where else None


def miss_text(atom: Atom, label: Label) -> str:
    """Return "the remote is not on the kitchen table", or, where the robot has just
    seen it elsewhere, "the remote is on the living table, not on the kitchen table"."""
    fact = fact_of(atom)
    thing, place = str(fact.args[0]), str(fact.args[1])
    seen = (
        next(
            (
                str(f.args[1])
                for f in sorted(label.snapshot.believed_facts())
                if f.pred is fact.pred and f.args[0] == thing and f.args[1] != place
            ),
            None,
        )
        if isinstance(label, Labels)
        else None
    )
    if seen is None:
        return not_so(atom, label)
    preposition = "on" if fact.pred is Pred.IS_PLACED else "near"
    return f"{label(thing)} is {preposition} {label(seen)}, not {preposition} {label(place)}"


def next_look(task: Task, label: Label) -> str:
    """Return where the plan looks next, as said ("look for the unicorn on the sofa")."""
    step = next((s for s in task.steps if s.action in ("findObj", "findPerson")), None)
    return "" if step is None else _step_text(step.action, step.args, label)


def conflict_reason(violation: Violation, step_words: str, label: Label) -> str:
    """Return why a step no longer fits, naming what proved false."""
    where = "a later step" if violation.later else "the next step"
    parts = [not_so(a, label) for a in violation.atoms]
    kind = "turned out false" if all(isinstance(a, Assumed) for a in violation.atoms) else "changed"
    return f"{where} ({step_words}) cannot work: {join(parts)} ({kind})"


def false_premise(task: Task, snapshot: KnowledgeSnapshot) -> str:
    """Return the failure report of a search: the premise and where the robot looked."""
    label = Labels(snapshot)
    wanted = next((w for w in task.goal.wanted if w.key in task.missing), None)
    wanted = wanted or next((w for w in task.goal.wanted if w.entity != "robot"), None)
    thing = "thing"
    if wanted is not None and wanted.entity is not None:  # "no Mary's book", not its id
        thing = label(wanted.entity).removeprefix("the ")
    elif wanted is not None:  # as asked: "no brown book", never "no book" beside the red one
        looks = [v for p, v in wanted.constraints if p in (Pred.SIZE, Pred.COLOUR)]
        thing = " ".join([*looks, wanted.word])
    hint = next((h for h in task.goal.assumptions if wanted and h.subject == wanted.key), None)
    room = hint.room if hint is not None else None
    rooms = {
        str(f.args[0]): str(f.args[1]) for f in snapshot.believed_facts() if f.pred is Pred.IN_ROOM
    }
    text = nothing_found_text(thing, room, task.searched, label, rooms.get)
    # the one it knows of is in someone's hands: say so, or the search reads as blind
    held = held_by_others(task.goal, snapshot).report()
    return f"{text}. {held}" if held else text


def conflicts_of(task: Task, found: Sequence[Violation], label: Label) -> list[Conflict]:
    """Return a Conflict event per violation, noting which wanted things went missing."""
    conflicts = []
    for violation in found:
        ref = task.ref_at(violation.index, label)
        why = conflict_reason(violation, ref.text, label)
        conflicts.append(Conflict(ref, violation.atoms, violation.later, reason=why))
        for atom in violation.atoms:
            task.missing.update(task.keys_of(str(fact_of(atom).args[0])))
    return conflicts
