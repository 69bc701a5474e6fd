"""A plan not proved shortest, with the steps it can do without taken out.

Goal by goal (asp/serial.py) each goal's steps come from a solve cut at a number of
conflicts, so a plan may carry steps nothing needs: a door opened and never passed,
a thing put down and picked up again, a walk round the house and back ("same for
Alex": 30 steps where 19 do). Taking out a run of steps that the rest of the plan
still works without (every later step applies, the goal holds at the end, the places
on the way are passed and the order said is kept) leaves a shorter plan of the same
kind, found in a few milliseconds, where a solver would need a proof.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from asp.actions import ActionModel, Operator, is_rigid
from asp.atoms import Atom
from asp.initial_state import Problem
from asp.passing import passed_at
from asp.plan_steps import plan_steps
from asp.result import PlanStep
from asp.said_order import out_of_said_order

LONGEST_RUN = 16
"""The longest run of steps tried out at once (a round of the house and back)."""


def shortened(
    problem: Problem, actions: Mapping[str, ActionModel], steps: Sequence[PlanStep]
) -> list[tuple[str, tuple[str, ...]]]:
    """Return the (action, args) of ``steps`` less every run of them the plan does not
    need, the shortest runs first and from the start, until none is left to take."""
    rigid = frozenset(a for a in problem.init if is_rigid(a))
    operators = [actions[s.action].ground(s.args, rigid) for s in steps]
    was_in_order = not out_of_said_order(problem, steps)
    cut = True
    while cut:
        cut = False
        states = _states(problem.init, operators)
        for length in range(1, min(LONGEST_RUN, len(operators)) + 1):
            for start in range(len(operators) - length + 1):
                rest = operators[:start] + operators[start + length:]
                if _works(problem, states[start], rest, start) and _keeps_its_word(
                    problem, actions, rest, was_in_order
                ):
                    operators, cut = rest, True
                    break
            if cut:
                break
    return [(o.name, o.args) for o in operators]


def _states(init: frozenset[Atom], operators: Sequence[Operator]) -> list[frozenset[Atom]]:
    states = [init]
    for operator in operators:
        states.append(operator.apply(states[-1]))
    return states


def _works(
    problem: Problem, state: frozenset[Atom], operators: Sequence[Operator], start: int
) -> bool:
    """Return whether ``operators`` from ``start`` on apply from ``state`` and the goal
    holds after the last (cheap: most runs taken out fail at the next step)."""
    for operator in operators[start:]:
        if not operator.applicable(state):
            return False
        state = operator.apply(state)
    return problem.goal_met(state)


def _keeps_its_word(
    problem: Problem,
    actions: Mapping[str, ActionModel],
    operators: Sequence[Operator],
    was_in_order: bool,
) -> bool:
    """Return whether the plan still passes every place on the way in turn and meets
    the goals in the order the person put them (and said them, where it did)."""
    steps = plan_steps(problem, actions, list(enumerate(((o.name, o.args) for o in operators), 1)))
    if isinstance(steps, str):
        return False
    if None in passed_at(problem, steps):
        return False
    if was_in_order and out_of_said_order(problem, steps):
        return False
    return _stated_order_kept(problem, steps)


def _stated_order_kept(problem: Problem, steps: Sequence[PlanStep]) -> bool:
    """Return whether the conditions the person ordered ("then") are first met in turn,
    and no goal said after a place on the way is met before the robot passes it (goals
    met at the start are in no order)."""
    states = [problem.init, *(s.expected_state_after for s in steps)]
    first = {
        r.key: next((t for t, state in enumerate(states) if r.met(state)), len(states))
        for r in problem.requirements
    }
    open_keys = {key for key, t in first.items() if t > 0}
    goal = problem.goal
    if any(first[a] > first[b] for a, b in goal.order if {a, b} <= open_keys):
        return False
    for number, at in enumerate(passed_at(problem, steps)):
        later = [k for k in goal.around_waypoint(number)[1] if k in open_keys]
        if at is not None and any(first[k] < at for k in later):
            return False
    return True
