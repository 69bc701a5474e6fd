"""The monitor's side of the loop (paper section VI-B): does the rest of the plan still
fit, is the goal met, and is what was just seen a better way (scenario 4)?

The findings come from asp/run/monitor.py (pure functions over facts); here they
become events and, where the plan no longer fits or a better one is found, a new plan.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

from asp.run import events as ev
from asp.run.briefing import conflicts_of, search_miss
from asp.run.context import Crew, labels
from asp.run.monitor import Violation, believed_state, goal_holds, meeting, violations
from asp.run.opportunity import first_chance, seen_words, weigh
from asp.run.planning import adopt_plan, plan, solve
from asp.run.report import join, met_text, whereabouts
from asp.run.task import Task
from kb.facts import Pred


def goal_reached(task: Task) -> bool:
    """Return True if the goal holds of enough things, not counting those that met it
    before the task began."""
    return goal_holds(task.goal, task.snapshot, task.excluded)


def met_already(task: Task) -> str:
    """Return the goal that held before the task began, in words ("Mary already has the
    red book")."""
    snapshot = task.snapshot
    said = [
        met_text(c, meeting(task.goal, c, snapshot, task.excluded), labels(task), snapshot.speaker)
        for c in task.goal.conditions
    ]
    return join(said)


def done_text(task: Task) -> str:
    """Return the words of a goal reached, with where each thing or person to find was
    found ("done: find Lisa (near the wardrobe in the guest bedroom)")."""
    label = labels(task)
    found = [
        where
        for c in task.goal.conditions
        if c.target is None and c.pred in (Pred.IS_NEAR, Pred.IS_PLACED, Pred.IN_ROOM)
        for thing in meeting(task.goal, c, task.snapshot, task.excluded)[:1]
        if (where := whereabouts(thing, label))
    ]
    return f"done: {task.goal_words}" + (f" ({join(found)})" if found else "")


def plan_still_fits(crew: Crew, task: Task) -> bool:
    """Return True if the rest of the plan fits what the robot believes now; if not,
    say what proved false and replan (a search going on says it in one line)."""
    found = violations(believed_state(task.snapshot), task.steps)
    if not found:
        return True
    miss = search_miss(task, found, labels(task))
    reason = report_conflicts(crew, task, found, said=miss is None)
    plan(crew, task, reason=miss or reason, searching=miss is not None)
    return False


def report_conflicts(
    crew: Crew, task: Task, found: Sequence[Violation], said: bool = True
) -> str:
    """Emit a Conflict per step that no longer fits; return the reason to replan.

    Not ``said``: the new plan says it (a search going on), the conflicts only
    record it."""
    conflicts = conflicts_of(task, found, labels(task))
    for conflict in conflicts:
        crew.emit(conflict if said else dataclasses.replace(conflict, reason=""))
    return conflicts[0].reason


def look_for_chances(crew: Crew, task: Task, new_things: tuple[str, ...]) -> None:
    """Take a newly seen thing that makes a better plan than the instance the plan
    fetches: fewer unconfirmed assumptions, or as many and shorter."""
    snapshot = task.snapshot
    chance = first_chance(task, snapshot, new_things)
    if chance is None:
        return
    weighed = weigh(chance, task, snapshot, lambda t, k: solve(crew, t, k))
    words = seen_words(chance.thing, labels(task))
    crew.emit(ev.Opportunity(chance.thing, chance.key, chance.instead_of, weighed.better, words))
    if weighed.better:
        adopt_plan(crew, task, weighed.problem, weighed.result)
        task.replans += 1
        label = labels(task)
        crew.emit(ev.Replanned(weighed.reason(label), task.refs(label), weighed.seconds))
