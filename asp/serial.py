"""A first plan fast: the goals reached one more at a time (the planner's anytime path).

Step by step (asp/search.py), proving that a horizon has no plan can take the solver
longer than a person waits: with many goals, or two grippers, the orders to rule out
multiply. Once the step-by-step search has spent its conflicts, the planner calls
``one_goal_at_a_time``: each goal in turn gets the fewest steps from where the fixed
steps for those before it end, within a window of ``SERIAL_WINDOW`` steps (the
horizons after it are waits, control.lp). Each is a search about as small as one
goal's, however many goals there are. Conflicts, not seconds, bound each search, so
the same problem gets the same plan under any load.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Protocol

import clingo

from asp.actions import Atom, Kind, fact_of
from asp.goal_order import serial_order
from asp.initial_state import Problem
from asp.instance import delivery_rows
from asp.result import PlanResult, PlanStatus, PlanStep

SERIAL_WINDOW = 8
"""Steps past the fixed ones in which the next goal is reached (more if need be)."""

SERIAL_CONFLICTS = 300
"""Conflicts the search for the next goal's fewest steps may take past its first plan."""

FIRST_MODEL_CONFLICTS = 3_000
"""Conflicts the search for the next goal may take to find a first plan in its window,
past SERIAL_CONFLICTS, before the window is made wider. (Without a limit, one window
of a five-room house took 10,000 conflicts and 2.7 s; with it a plan two steps
longer came in 0.8 s: benchmarks/hard_plan_bench.py, seed 36.)"""

ANYTIME_FROM = 4
"""Deliveries from which, with two grippers or more (or with one more delivery and
one gripper), the goals are reached one more at a time from the start (anytime),
with no step-by-step search first. With more hands the orders of pickups and
handovers to rule out multiply: on benchmarks/hard_plan_bench.py's dev seeds step
by step found no plan within its conflicts on any of those eleven problems, and the
cut search cost half their time. With one gripper four deliveries go one after
another, and step by step finds the shortest plan in a fraction of a second
(benchmarks/plan_bench.py), where one goal at a time made them up to 5 steps longer."""


ANYTIME_TASKS_FROM = 3
"""Goal rows other than where the robot ends (deliveries and finds) from which, with two
grippers or more, the goals are reached one more at a time from the start too. A
find is a stop of its own to order among the others: on the dev seeds of
benchmarks/hard_plan_bench.py step by step found no plan within its conflicts on
any of the three such problems below ANYTIME_FROM (three deliveries, with a find or
without), and the cut search cost about half their time; the plans came out as
long, or shorter. (In a small house step by step proves the shortest plan of such a
mix in a fraction of a second: ANYTIME_TASKS_ROOMS.)"""

ANYTIME_TASKS_ROOMS = 10
"""Rooms from which ANYTIME_TASKS_FROM applies."""


def goal_by_goal_first(problem: Problem) -> bool:
    """Return whether step by step has too many orders of the goals to rule out (see
    ANYTIME_FROM and ANYTIME_TASKS_FROM)."""
    hands = len(problem.domains.get(Kind.GRIPPER, ()))
    # (things of one goal row are twins, one order of them as good as any: "put five
    # pepsis on the table" is one row, and goal by goal could not split it)
    if delivery_rows(problem) >= ANYTIME_FROM + (1 if hands < 2 else 0):
        return True
    tasks = sum(1 for r in problem.requirements if not robot_goal(r.candidates))
    rooms = len(problem.domains.get(Kind.ROOM, ()))
    return hands >= 2 and tasks >= ANYTIME_TASKS_FROM and rooms >= ANYTIME_TASKS_ROOMS


class Horizons(Protocol):
    """What the goal-by-goal search needs of the planner's search (asp/search.py)."""

    ctl: clingo.Control
    problem: Problem
    horizon: int
    """The horizons grounded so far (the step-by-step search may have grounded more
    than the next goal's window)."""
    max_horizon: int
    solve_s: float

    def clock(self) -> float: ...

    def out_of_time(self) -> bool: ...

    def interrupted(self) -> bool: ...

    def skip_to(self, horizon: int) -> bool: ...

    def bound_at(self, horizon: int) -> clingo.Symbol | None: ...

    def stopped(self) -> PlanResult: ...

    def result(
        self,
        status: PlanStatus,
        steps: tuple[PlanStep, ...] = (),
        explanation: str = "",
        interrupted: bool = False,
    ) -> PlanResult: ...


def configure(control: clingo.Control, **options: str) -> None:
    """Set solve options of ``control`` for its next solve calls (models, solve_limit...)."""
    config = control.configuration.solve
    assert isinstance(config, clingo.Configuration)
    for key, value in options.items():
        setattr(config, key, value)


def one_goal_at_a_time(search: Horizons) -> list[clingo.Symbol] | PlanResult:
    """Return the steps (occurs/2) of a plan that reaches the goals one more at a time
    (the robot's own place last), or why there is none.

    (Letting the solver pick the nearest goal next made plans no shorter on the dev
    seeds of benchmarks/hard_plan_bench.py, and took longer.)
    """
    requirements = search.problem.requirements
    said = sorted(range(len(requirements)), key=lambda k: robot_goal(requirements[k].candidates))
    order = serial_order(search.problem, said)
    configure(search.ctl, models="0", opt_mode="opt")
    serial = clingo.Function("serial")
    search.ctl.assign_external(serial, True)
    fixed: list[clingo.Symbol] = []
    for reached in range(1, len(order) + 1):
        h = len(fixed)
        while True:
            # The next goal's fewest steps within SERIAL_WINDOW steps past the fixed
            # ones (past the window, waits): one optimisation, small.
            h = min(search.max_horizon, h + SERIAL_WINDOW)
            # (skip_to: every horizon up to h, or none if the budget has no room)
            if search.out_of_time() or not search.skip_to(h):
                return search.stopped()
            held = [_numbers("part", k, h) for k in order[:reached]]
            # (and, but for the last goal, the bound on the steps the window leaves)
            ahead = search.bound_at(h) if reached < len(order) else None
            shown = _solve_step(search, held + ([ahead] if ahead is not None else []), fixed, h)
            if shown is None:
                return search.stopped()
            if shown:
                fixed = until_met(shown, h, set(order[:reached]), ahead is not None)
                break
            if h >= search.max_horizon:
                return search.result(
                    PlanStatus.UNSOLVABLE,
                    explanation=f"I found no plan of up to {search.max_horizon} steps",
                )
    search.ctl.assign_external(serial, False)
    return fixed


def until_met(
    shown: list[clingo.Symbol], h: int, goals: set[int], looked_ahead: bool = False
) -> list[clingo.Symbol]:
    """Return the steps of ``shown`` up to the first after which ``goals`` all hold;
    ``looked_ahead``, up to the last after which they hold and that needs no next step.

    A model the conflict limit cut short may have steps it need not have after the
    goals hold. Where the window weighed the bound on the steps left, those after
    may pick up or hand over what later goals need, and they stay; but a move or a
    look at the end would bind the next goal's first step (control.lp: the next
    step must use it, and a pickup follow a look), which could leave that search no
    way on, so they go.
    """
    met: dict[int, set[int]] = {}
    passed: dict[int, int] = {}  # waypoint -> the first step it was passed at (visit.lp)
    robot_goal_k: int | None = None
    for s in shown:
        if s.name == "met":
            met.setdefault(s.arguments[1].number, set()).add(s.arguments[0].number)
        elif s.name == "passed":
            number, t = s.arguments[0].number, s.arguments[1].number
            passed[number] = min(t, passed.get(number, t))
        elif s.name == "after_waypoints":
            robot_goal_k = s.arguments[0].number
    # The robot's own goal may hold before it went its way: it is met once it has.
    way_done = passed[max(passed)] if passed and robot_goal_k in goals else 0
    met = {t: holding for t, holding in met.items() if t >= way_done}
    end = min((t for t, holding in met.items() if goals <= holding), default=h)
    steps = sorted(
        (s for s in shown if s.name == "occurs" and s.arguments[0].name != "wait"),
        key=lambda s: s.arguments[1].number,
    )
    if looked_ahead:
        action = {s.arguments[1].number: s.arguments[0].name for s in steps}

        def free(t: int) -> bool:  # the last step up to t needs no next one
            return action.get(max((k for k in action if k <= t), default=0)) not in _FOLLOWED_UP

        end = max((t for t, holding in met.items()
                   if goals <= holding and end <= t <= h and free(t)), default=end)
    return [s for s in steps if s.arguments[1].number <= end]


_FOLLOWED_UP = frozenset({"moveTo", "moveIn", "travel", "goTo", "findObj"})
"""Actions that bind the step after them (control.lp), or are only worth it for it."""


def robot_goal(candidates: Iterable[Atom]) -> bool:
    """Return True for a goal about where the robot itself ends up."""
    return any(str(fact_of(c).args[0]) == "robot" for c in candidates)


def _wait(t: int) -> clingo.Symbol:
    return clingo.Function("occurs", [clingo.Function("wait"), clingo.Number(t)])


def _numbers(name: str, *numbers: int) -> clingo.Symbol:
    return clingo.Function(name, [clingo.Number(n) for n in numbers])


def _solve_step(
    search: Horizons, held: list[clingo.Symbol], fixed: list[clingo.Symbol], h: int
) -> list[clingo.Symbol] | None:
    """Return the best model with the externals ``held`` true, the steps ``fixed``
    and waits past ``h`` ([] if there is none; None if stopped): ``SERIAL_CONFLICTS``
    past the first model. Where those find none, ``FIRST_MODEL_CONFLICTS`` more; if
    those find none either, [] too (a wider window has more ways to the goal:
    looking on in this one took 10,000 conflicts and 2.7 s on a five-room house),
    unless ``h`` is the last horizon: then without a limit."""
    # (an external cannot be assumed true while it is false: assign it)
    for atom in held:
        search.ctl.assign_external(atom, True)
    try:
        # Past h, waits: the goals held are met by h, and waiting keeps them. Left
        # free, the horizons the step-by-step search grounded past h (twenty more on
        # six goals) made finding a first model take seconds.
        waits = [(_wait(t), True) for t in range(h + 1, search.horizon + 1)]
        assumptions = [(s, True) for s in fixed] + waits
        shown, unknown, _ = _solve_under(search, assumptions, SERIAL_CONFLICTS)
        if unknown and shown == []:
            last = h >= search.max_horizon
            limit = None if last else FIRST_MODEL_CONFLICTS
            shown, _, cost = _solve_under(search, assumptions, limit, first_only=True)
            if shown:
                # then SERIAL_CONFLICTS to better it, as where the first came at once:
                # optimising on to FIRST_MODEL_CONFLICTS took half of a 1 s plan (40
                # rooms, three grippers) to pass two doors fewer
                better, _, better_cost = _solve_under(search, assumptions, SERIAL_CONFLICTS)
                if better is None:
                    return None
                if better and better_cost <= cost:
                    shown = better
        return shown
    finally:
        for atom in held:
            search.ctl.assign_external(atom, False)


def _solve_under(
    search: Horizons,
    assumptions: list[tuple[clingo.Symbol, bool]],
    conflicts: int | None,
    first_only: bool = False,
) -> tuple[list[clingo.Symbol] | None, bool, list[int]]:
    """Return the best model's shown atoms under ``assumptions`` within ``conflicts``
    ([] if none; None if stopped), whether the conflicts ran out before the solver
    knew there is none better, and the model's cost; ``first_only``: the first model
    found, not the best."""
    found: list[clingo.Symbol] = []
    cost: list[int] = []

    def on_model(model: clingo.Model) -> bool:
        found[:] = model.symbols(shown=True)
        cost[:] = model.cost
        return not first_only

    configure(search.ctl, solve_limit="umax" if conflicts is None else str(conflicts))
    began = search.clock()
    result = search.ctl.solve(assumptions=assumptions, on_model=on_model)
    search.solve_s += search.clock() - began
    # (a solve that ended on its own counts, however late: see Search.solve)
    if result.interrupted or search.interrupted():
        return None, False, cost
    return found, bool(result.unknown), cost
