"""Among equally short plans, the one that meets the goals in the order they were said.

The solver picks any of the equally short plans, and which one follows the order its
atoms come in: in scenario 4 of benchmarks/scenario_bench.py ("bring me a coke and a
beer") it fetched the beer first, from where it had last been seen, and walked there
for nothing (19 actions where the coke first takes 16). So where the first plan found
step by step meets two goals out of the order the person said them, the same horizon
is solved once more with that order kept (asp/encodings/order.lp, said_check), and
that plan is taken if it is as good. Goal by goal (asp/serial.py) the goals are
reached in the order said already. Room to room (large houses, three deliveries or
more) the plan stays as found: there the second solve would optimise the doors
passed all over again (asp/search.py, Search.solved).

The order's rules are grounded only then: grounded from the start, unused, they
changed the solver's other choices (longer plans goal by goal on
benchmarks/hard_plan_bench.py, where no order is at stake).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

import clingo

from asp import symbols
from asp.initial_state import Problem
from asp.result import PlanStep
from kb.frames import ROBOT

SAID_ORDER_CONFLICTS = 1_000
"""Conflicts the solve in the order said may take: where the order costs a step,
proving that no plan of the horizon keeps it can take as long as the first solve;
past these the first plan stands (counted in conflicts, so never by the clock)."""

SAID_ORDER_WORK = 3_000_000
"""Conflicts times ground atoms it may take (at most SAID_ORDER_CONFLICTS): a
conflict costs about in proportion to the program (see asp/search.py, EXACT_WORK)."""


class Solver(Protocol):
    """What the second solve needs of the planner's search (asp/search.py)."""

    ctl: clingo.Control
    horizon: int
    cost: list[int]
    """The optimisation cost of the last model found."""
    optimal: bool

    def solve(self, conflicts: int | None = None) -> object: ...

    def ground(self, parts: list[tuple[str, Sequence[clingo.Symbol]]]) -> None: ...


def said_order(problem: Problem) -> list[tuple[int, int]]:
    """Return the (earlier, later) pairs of requirement numbers in the order the person
    said them, where both stay met once met and neither is met yet. (Where the robot
    ends, or a thing or person found, is met anew wherever the robot goes, and
    orders nothing; see Goal.order.)"""
    requirements = problem.requirements
    conditions = problem.goal.conditions
    if len(conditions) != len(requirements):
        return []
    lasting = [
        k for k, (condition, requirement) in enumerate(zip(conditions, requirements, strict=True))
        if ROBOT not in (condition.subject, condition.target) and condition.target is not None
        and not requirement.met(problem.init)
    ]
    return [(earlier, later) for i, earlier in enumerate(lasting) for later in lasting[i + 1:]]


def out_of_said_order(problem: Problem, steps: Sequence[PlanStep]) -> bool:
    """Return whether ``steps`` meet a goal before one said before it."""
    pairs = said_order(problem)
    if not pairs:
        return False
    states = [problem.init, *(step.expected_state_after for step in steps)]
    first_met = [
        next((t for t, state in enumerate(states) if requirement.met(state)), len(states))
        for requirement in problem.requirements
    ]
    return any(first_met[later] < first_met[earlier] for earlier, later in pairs)


def in_said_order(search: Solver, problem: Problem) -> list[clingo.Symbol] | None:
    """Return the shown atoms of a plan of the horizon searched that keeps the order
    said and costs no more than the last one found, or None.
    ``search.cost`` and ``search.optimal`` are left as they were when there is none."""
    first_cost, first_optimal = search.cost, search.optimal
    with search.ctl.backend() as backend:
        for earlier, later in said_order(problem):
            backend.add_rule([backend.add_atom(symbols.predicate("said", earlier, later))])
    search.ground([("said_base", []),
                   *(("said_check", [clingo.Number(t)]) for t in range(search.horizon + 1))])
    keep = clingo.Function("keep_said_order")
    search.ctl.assign_external(keep, True)
    atoms = max(1, len(search.ctl.symbolic_atoms))
    try:
        ordered = search.solve(max(1, min(SAID_ORDER_CONFLICTS, SAID_ORDER_WORK // atoms)))
    finally:
        search.ctl.assign_external(keep, False)
    if isinstance(ordered, list) and ordered and search.cost <= first_cost:
        # as good as a plan proved best is best too
        search.optimal = search.optimal or (first_optimal and search.cost == first_cost)
        return ordered
    search.cost, search.optimal = first_cost, first_optimal
    return None
