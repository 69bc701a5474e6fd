"""Where a plan passes the places on the robot's way (the goal's waypoints)."""

from __future__ import annotations

from collections.abc import Sequence

from asp.initial_state import Problem
from asp.result import PlanStep

__all__ = ["passed_at"]


def passed_at(problem: Problem, steps: Sequence[PlanStep]) -> list[int | None]:
    """Return, for each waypoint of the goal in turn, the first step at which the robot
    is there after the waypoint before it, with the conditions said before it met
    (None: never)."""
    states = [problem.init, *(step.expected_state_after for step in steps)]
    row = {r.key: r for r in problem.requirements}
    out: list[int | None] = []
    after = 0
    for number, fact in enumerate(problem.goal.waypoint_facts()):
        earlier = [row[k] for k in problem.goal.around_waypoint(number)[0] if k in row]
        step = next(
            (t for t in range(after, len(states))
             if fact in states[t] and all(r.met(states[t]) for r in earlier)),
            None,
        )
        out.append(step)
        after = len(states) if step is None else step + 1
    return out
