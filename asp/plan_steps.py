"""A plan's steps as the action models see them: each applied in turn from the start.

The solver's occurs/2 atoms say which actions happen when; the executive and the
monitor need each step's preconditions and effects and the state expected after it.
Replaying the steps through asp/actions.py gives those, and checks that the encoding
and the action models agree (an internal error, not a plan, where they do not).
"""

from __future__ import annotations

from collections.abc import Mapping

from asp.actions import ActionModel, is_rigid
from asp.initial_state import Problem
from asp.result import PlanStep
from asp.trips import Occurs


def plan_steps(
    problem: Problem, actions: Mapping[str, ActionModel], occurs: Occurs
) -> tuple[PlanStep, ...] | str:
    """Return the steps of ``occurs`` applied from ``problem.init``, or why they are no
    plan of it (an internal error: a step that does not apply, or the goal missed)."""
    rigid = frozenset(a for a in problem.init if is_rigid(a))
    state = problem.init
    steps = []
    for t, (name, args) in occurs:
        operator = actions[name].ground(args, rigid)
        if not operator.applicable(state):
            missing = ", ".join(sorted(map(str, operator.missing(state))))
            return f"internal error: {operator} lacks {missing}"
        add, delete = operator.effects(state)
        state = operator.apply(state)
        steps.append(
            PlanStep(
                t=t,
                action=name,
                args=args,
                preconditions=operator.preconditions,
                absent=operator.absent,
                add=add - delete,
                delete=delete - add,
                expected_state_after=state,
            )
        )
    if not problem.goal_met(state):
        return "internal error: the plan misses the goal"
    return tuple(steps)
