"""A goal as JSON, for scripts that check what a command was taken to mean."""

from __future__ import annotations

from typing import Any

from asp.goals import Goal, Wanted


def goal_to_json(goal: Goal) -> dict[str, Any]:
    """Return each condition as {pred, thing, target}: the thing is the Wanted it is
    about (its type, count, the one entity if named, and its qualities)."""
    return {
        "conditions": [
            {
                "pred": condition.pred.value,
                "thing": wanted_to_json(goal.wanted_by_key(condition.subject)),
                "target": condition.target,
                **({"within": condition.within} if condition.within else {}),
            }
            for condition in goal.conditions
        ],
    }


def wanted_to_json(wanted: Wanted) -> dict[str, Any]:
    return {
        "type": wanted.type,
        "count": wanted.count,
        "entity": wanted.entity,
        "qualities": {pred.value: value for pred, value in wanted.constraints},
    }
