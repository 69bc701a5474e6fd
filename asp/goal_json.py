"""A goal as JSON, for scripts that check what a command was taken to mean."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from asp.goals import Condition, Goal, Wanted


def goal_to_json(
    goal: Goal, met_from: Sequence[int | None] = (), passed_at: Sequence[int | None] = ()
) -> dict[str, Any]:
    """Return each condition as {pred, thing, target}: the thing is the Wanted it is
    about (its type, count, the one entity if named, and its qualities), and, given
    ``met_from``, the plan step from which it holds. ``order`` lists the (first, then)
    pairs of condition numbers the person put in order. The waypoints follow the
    conditions, marked "waypoint", with the step the plan passes each (``passed_at``)
    as their "met_from_step"."""
    number = {condition.subject: k for k, condition in enumerate(goal.conditions)}
    conditions = [
        _condition_json(goal, condition, met_from[k : k + 1])
        for k, condition in enumerate(goal.conditions)
    ]
    conditions += [
        {**_condition_json(goal, waypoint, passed_at[k : k + 1]), "waypoint": True}
        for k, waypoint in enumerate(goal.waypoints)
    ]
    data: dict[str, Any] = {"conditions": conditions}
    if goal.order:
        data["order"] = [[number[first], number[then]] for first, then in goal.order]
    return data


def _condition_json(
    goal: Goal, condition: Condition, step: Sequence[int | None]
) -> dict[str, Any]:
    """``step``: the plan step it holds from (None: not at the end), if one is known."""
    return {
        "pred": condition.pred.value,
        "thing": wanted_to_json(goal.wanted_by_key(condition.subject)),
        "target": condition.target,
        **({"within": condition.within} if condition.within else {}),
        **({"met_from_step": step[0]} if step else {}),
    }


def wanted_to_json(wanted: Wanted) -> dict[str, Any]:
    return {
        "type": wanted.type,
        "count": wanted.count,
        "entity": wanted.entity,
        "qualities": {pred.value: value for pred, value in wanted.constraints},
    }
