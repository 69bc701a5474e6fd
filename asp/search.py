"""One search for a plan (asp/planner.py runs it): set up, step by step, or goal by goal.

Set up: the encoding and the problem's facts (as Symbols) go to a fresh clingo
Control; the base program and the start are grounded, relaxed reachability says at
once what can never hold, and the lower bound says how many steps a plan needs at
least. Step by step: the horizons up to the bound are grounded in chunks of sizes
fixed in advance (asp/budget.py says only whether a chunk fits), then one more at a
time, each queried, so the first plan found is a shortest one. Anytime: once the
step-by-step search has spent its conflicts (EXACT_CONFLICTS), or from the start
where the orders of many deliveries would multiply (asp/serial.py), the goals are
reached one more at a time (asp/serial.py). Room to room, the trips of the plan are
expanded door by door (asp/trips.py) and, with ``prove``, checked door by door for a
shorter plan.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from typing import TYPE_CHECKING, Literal

import clingo

from asp import symbols
from asp.actions import Atom, Kind
from asp.budget import Exhausted, GroundBudget, resident_mb
from asp.explain import explain_unreachable
from asp.initial_state import Problem
from asp.instance import deliveries, estimates, instance_facts, more_bound, things_moved
from asp.plan_steps import plan_steps
from asp.result import PlanResult, PlanStats, PlanStatus, PlanStep
from asp.said_order import in_said_order, out_of_said_order
from asp.serial import configure, goal_by_goal_first, one_goal_at_a_time
from asp.shorten import shortened
from asp.trips import door_by_door

if TYPE_CHECKING:
    from asp.planner import Planner


class _Cut:
    """A solve that ran out of its conflicts before it knew whether a plan exists."""


_CUT = _Cut()

FIRST_CHUNK = 8
"""Horizons grounded in the first call of skip_to (see there)."""

EXACT_WORK = 24_000_000
"""Conflicts times ground atoms the step-by-step search may take (at most
EXACT_CONFLICTS): a conflict costs about in proportion to the program, so in a
program of 40,000 atoms (six goals, or 40 rooms with closed doors) 2,000 conflicts
took 5-8 s and still ended in the plan found goal by goal; 600 take 2 s. Counted in
atoms, like the conflicts, so that the plan does not depend on the machine."""

ROOM_TRAVEL_DELIVERIES = 3
"""Deliveries from which trips are planned room to room in any house: the orders to
try grow with the count, and room to room they were 1.5-2x faster at four deliveries
(five rooms and 40), with plans of the same lengths (benchmarks/plan_bench.py)."""


class Search:
    """One search for a plan of one problem: set up, then step by step or goal by goal."""

    def __init__(
        self, planner: Planner, problem: Problem, door_by_door_within: Search | None = None
    ) -> None:
        """A search for ``problem``; ``door_by_door_within`` makes it the check of that
        room-to-room search's plan: door by door, by its deadline, and only for a plan
        shorter than it found."""
        self.planner = planner
        self.problem = problem
        self.start = planner.clock()
        self.deadline = self.start + planner.time_limit_s
        self.ground_s = 0.0
        self.solve_s = 0.0
        self.horizon = 0
        self.max_horizon = planner.max_horizon
        rooms = len(problem.domains.get(Kind.ROOM, ()))
        self.room_travel = (
            rooms >= planner.room_travel_from or deliveries(problem) >= ROOM_TRAVEL_DELIVERIES
        )
        if door_by_door_within is not None:
            self.room_travel = False
            self.start, self.deadline = door_by_door_within.start, door_by_door_within.deadline
        self.budget = GroundBudget(self.deadline, planner.memory_limit_mb, planner.clock)
        # The door-by-door check of a plan (prove) wants a proof, not a plan: no cut.
        self.exact_conflicts = planner.exact_conflicts if door_by_door_within is None else None
        self.bound = 0
        self.more_bound = more_bound(problem)
        """Ground the rest of the lower bound too (bound.lp), for what it counts."""
        self.anytime_first = door_by_door_within is None and goal_by_goal_first(problem)
        """Reach the goals one more at a time from the start (asp/serial.py, ANYTIME_FROM)."""
        self.bounding = estimates(problem) and not self.anytime_first
        """Ground each horizon's lower bound (state(t), control.lp); without the
        estimate there is none past the start, and its rules only cost grounding
        (goal by goal no horizon is queried whole)."""
        self.floor = 0
        """Goal by goal: the horizon below which none has a plan (see anytime)."""
        self.bounded: set[int] = set()
        """The horizons whose lower bound (bound_parts) is grounded."""
        self.optimal = True
        """Step by step: no shorter plan at this horizon (room to room: none passing
        fewer doors); goal by goal: no longer than ``floor``."""
        self.room_proved = False
        """Room to room: no plan at any horizon is shorter door by door."""
        self.cost: list[int] = []
        """The optimisation cost of the last model solve() found."""
        # Room to room, the first horizon with a plan has one of fewest steps; the
        # solver goes on to the one of those (or of fewer, with waits) shortest door
        # by door (models=0: until proved optimal).
        models = "--models=0" if self.room_travel else "--models=1"
        self.ctl = planner._factory(["--warn=none", models])

    # -- the loop -------------------------------------------------------------------

    def run(self) -> PlanResult:
        self.ground_base()
        unmet = self.unmet()
        if unmet:
            message = explain_unreachable(self.problem, unmet, self.reached(), self.planner.actions)
            return self.result(PlanStatus.UNSOLVABLE, explanation=message)
        cut_off = self.unreached_waypoints()
        if cut_off:  # said at once, not after searching every horizon
            return self.result(PlanStatus.UNSOLVABLE, explanation=cut_off)
        self.bound = self.bound_at_start()
        if self.bound > self.max_horizon:
            return self.result(PlanStatus.UNSOLVABLE, explanation=self.too_long())
        if self.anytime_first:
            return self.anytime(self.bound)
        if not self.skip_to(self.bound):
            return self.stopped()
        if self.exact_conflicts is not None:
            atoms = max(1, len(self.ctl.symbolic_atoms))
            self.exact_conflicts = min(self.exact_conflicts, EXACT_WORK // atoms)
        while True:
            query = clingo.Function("query", [clingo.Number(self.horizon)])
            self.ctl.assign_external(query, True)
            outcome = self.solve(self.exact_conflicts)
            if isinstance(outcome, list) and self.room_travel and self.cost and self.optimal:
                # a plan of H steps room to room has at least H door by door: where
                # every horizon up to one short of this plan's length was searched,
                # none is shorter (searching on past its horizon, for one with more
                # stops and fewer doors, cost the default house's four deliveries
                # 0.35 s more, and found one step fewer on one of 48 seeds)
                self.room_proved = self.cost[0] - 1 <= self.horizon
            if isinstance(outcome, list):
                return self.solved(outcome, step_by_step=True)
            if outcome is None:
                return self.stopped()
            self.ctl.release_external(query)
            if self.exact_conflicts is not None:
                self.exact_conflicts -= int(self.ctl.statistics["solving"]["solvers"]["conflicts"])
                if outcome is _CUT or self.exact_conflicts <= 0:
                    return self.anytime(self.horizon)
            if self.horizon >= self.max_horizon:
                return self.result(
                    PlanStatus.UNSOLVABLE,
                    explanation=f"I found no plan of up to {self.horizon} steps",
                )
            if self.out_of_time() or not self.add_horizons(1):
                return self.stopped()

    def anytime(self, floor: int) -> PlanResult:
        """Find a plan one goal at a time, when step by step takes too long.

        Step by step, proving that a horizon has no plan can take the solver longer
        than a person waits (with many goals, or two grippers, the orders to rule out
        multiply). So once the horizons have taken ``EXACT_CONFLICTS`` between them,
        the goals are reached one more at a time, each in the fewest steps from where
        the steps for those before it end: a search about as small as one goal's.
        The plan is marked optimal only if it is no longer than ``floor``: the
        horizon the step by step search was cut at (every shorter one was proved
        plan-less), or the lower bound at the start.
        """
        # Goal by goal no horizon is queried whole: the horizons to come need no
        # lower bound (grounding it doubled their cost on 6 goals in 20 rooms).
        self.bounding = False
        self.floor = floor
        serial = one_goal_at_a_time(self)
        if not isinstance(serial, list):
            return serial
        self.optimal = len(serial) <= floor
        return self.solved(serial)

    def ground_base(self) -> None:
        """Add the encoding and the problem, and ground what holds at every step."""
        self.ctl.add("base", [], self.planner._program)
        self.add_instance()
        self.ground([("base", []), *([("bound_base", [])] if self.more_bound else [])])

    def bound_at_start(self) -> int:
        """Ground the start (horizon 0) and return the lower bound on the plan length."""
        self.ground([*self.bound_parts(clingo.Number(0)), ("check", [clingo.Number(0)])])
        self.bounded.add(0)
        return self.steps_needed()

    def steps_needed(self) -> int:
        """Return the lower bound on the plan length at the start (0 if none)."""
        bounds = self.ctl.symbolic_atoms.by_signature("steps_left", 2)
        return max(
            (a.symbol.arguments[1].number for a in bounds
             if a.is_fact and a.symbol.arguments[0].number == 0),
            default=0,
        )

    def skip_to(self, horizon: int) -> bool:
        """Ground every horizon up to ``horizon``: no shorter plan exists. Return False
        when the time or memory left cannot take them (``budget.exhausted`` says which).

        One ground call per step costs more than the steps themselves (each call has a
        fixed cost), and solving a horizon the bound rules out only proves it again;
        but one call for all of them cannot be stopped. So the chunks double in size,
        each started only if the budget, taught by the ones before, has room for it.
        The first is FIRST_CHUNK horizons: a house the size of the default one grounds
        a whole short plan in one call (three calls cost 20 ms more on "bring me a
        coke"), and a task big enough to outrun the limit shows it after a few.
        """
        chunk = FIRST_CHUNK
        while self.horizon < horizon:
            if not self.add_horizons(min(chunk, horizon - self.horizon)):
                return False
            chunk *= 2
        return True

    def add_horizons(self, count: int) -> bool:
        """Ground the next ``count`` horizons; return False, grounding none, if the
        budget has no room for them all (never fewer: see asp/budget.py)."""
        if self.out_of_time() or not self.budget.fits(count):
            return False
        parts: list[tuple[str, Sequence[clingo.Symbol]]] = []
        for step in range(self.horizon + 1, self.horizon + count + 1):
            t = clingo.Number(step)
            # (state(t): the lower bound at t, which only the step-by-step search uses;
            # limit(t) cuts horizon t by it, needed only where t may be queried: the
            # bound at the start, skip_to keeps)
            bound = self.bound_parts(t) if self.bounding else []
            if self.bounding:
                self.bounded.add(step)
            if self.bounding and step >= self.bound:
                bound.append(("limit", [t]))
            parts += [("step", [t]), *bound, ("check", [t])]
        before_mb, began = resident_mb(), self.planner.clock()
        self.ground(parts)
        self.budget.record(count, self.planner.clock() - began, resident_mb() - before_mb)
        self.horizon += count
        return True

    def bound_parts(self, t: clingo.Symbol) -> list[tuple[str, Sequence[clingo.Symbol]]]:
        """Return the program parts of the lower bound at step ``t``."""
        parts: list[tuple[str, Sequence[clingo.Symbol]]] = [("state", [t])]
        return [*parts, ("bound_state", [t])] if self.more_bound else parts

    def bound_at(self, horizon: int) -> clingo.Symbol | None:
        """Return the external that weighs the lower bound at ``horizon`` into the
        optimisation (bound.lp's ahead/1), its rules grounded if they are not yet;
        None where the problem has no bound past the start (no estimate)."""
        if not estimates(self.problem):
            return None
        if horizon not in self.bounded:
            self.ground(self.bound_parts(clingo.Number(horizon)))
            self.bounded.add(horizon)
        return clingo.Function("ahead", [clingo.Number(horizon)])

    def out_of_time(self) -> bool:
        return self.interrupted() or self.planner.clock() >= self.deadline

    def clock(self) -> float:
        return self.planner.clock()

    def interrupted(self) -> bool:
        """Return whether interrupt() was called (the deadline aside)."""
        return self.planner._interrupted.is_set()

    def ground(self, parts: list[tuple[str, Sequence[clingo.Symbol]]]) -> None:
        began = self.planner.clock()
        self.ctl.ground(parts)
        self.ground_s += self.planner.clock() - began

    def solve(
        self, conflicts: int | None = None
    ) -> list[clingo.Symbol] | Literal[False] | None | _Cut:
        """Return the shown atoms of a model, False if there is none, None if stopped,
        _CUT if ``conflicts`` ran out before the solver knew."""
        found: list[clingo.Symbol] = []

        def on_model(model: clingo.Model) -> None:
            # each model is better than the one before: keep the last
            found[:] = model.symbols(shown=True)
            self.cost = list(model.cost)

        configure(self.ctl, solve_limit="umax" if conflicts is None else str(conflicts))
        began = self.planner.clock()
        # Synchronous: a solve thread per horizon costs more than most solves; the
        # watchdog (see Planner.plan) interrupts this call at the deadline.
        result = self.ctl.solve(on_model=on_model)
        self.solve_s += self.planner.clock() - began
        # A solve that ended on its own counts, however late: the deadline only stops
        # one still running (else a plan found just before it was thrown away, or kept,
        # by how loaded the machine was).
        stopped = result.interrupted or self.interrupted()
        if found and self.room_travel and not self.interrupted():
            # out of time or conflicts while optimising the trips: the best plan so far
            self.optimal = not stopped and bool(result.exhausted)
            return found
        if stopped:
            return None
        if result.unknown:
            return _CUT
        return found if result.satisfiable else False

    # -- input and output -------------------------------------------------------------

    def add_instance(self) -> None:
        """Pass the problem to clingo as Symbols, never as program text."""
        # Sorted: the facts come from sets, whose order changes with PYTHONHASHSEED,
        # and the solver's choices follow the order atoms arrive in; sorted, the same
        # problem gives the same plan on every run.
        # By text: comparing Symbols calls into clingo for every pair (12 ms a plan).
        facts = sorted(
            instance_facts(self.problem, self.planner.actions, self.room_travel), key=str
        )
        with self.ctl.backend() as backend:
            for symbol in facts:
                backend.add_rule([backend.add_atom(symbol)])

    def unmet(self) -> tuple[int, ...]:
        atoms = self.ctl.symbolic_atoms.by_signature("unmet", 1)
        return tuple(sorted(a.symbol.arguments[0].number for a in atoms if a.is_fact))

    def unreached_waypoints(self) -> str:
        """Return why the robot can never pass a place on its way ("" if it can)."""
        facts = self.problem.goal.waypoint_facts()
        reached = self.reached() if facts else frozenset()
        places = [str(f.args[1]) for f in facts if f not in reached]
        if not places:
            return ""
        names = " or ".join(self.problem.labels.get(p, p.replace("_", " ")) for p in places)
        return f"I see no way to get to {names} from what I know."

    def reached(self) -> frozenset[Atom]:
        return frozenset(
            symbols.symbol_atom(a.symbol.arguments[0])
            for a in self.ctl.symbolic_atoms.by_signature("reach", 1)
        )

    def solved(self, shown: list[clingo.Symbol], step_by_step: bool = False) -> PlanResult:
        """Return the plan of the model ``shown``; ``step_by_step`` (a model of the
        horizon searched), one no longer in the order said instead where that is
        another (asp/said_order.py)."""
        steps = self.steps_of(shown)
        if isinstance(steps, str):
            return self.result(PlanStatus.ERROR, explanation=steps)
        # (Door by door only: room to room the second solve optimises the doors passed
        # all over again, and on benchmarks/hard_plan_bench.py it cost more than it found.)
        if step_by_step and not self.room_travel and out_of_said_order(self.problem, steps):
            first = self.cost, self.optimal
            ordered = in_said_order(self, self.problem)
            in_order = self.steps_of(ordered) if ordered is not None else ""
            if isinstance(in_order, tuple) and len(in_order) <= len(steps):
                steps = in_order
            else:
                self.cost, self.optimal = first
        if self.room_travel or not self.optimal:
            # not proved shortest: a step the rest does without goes (asp/shorten.py)
            kept = plan_steps(self.problem, self.planner.actions, list(enumerate(
                shortened(self.problem, self.planner.actions, steps), start=1)))
            if isinstance(kept, tuple) and len(kept) < len(steps):
                steps = kept
                # no longer than every horizon proved plan-less: shortest after all
                self.optimal = self.optimal or (not self.room_travel and len(steps) <= self.floor)
        found = self.result(PlanStatus.SOLVED, steps=steps)
        # (self.optimal: the room-to-room search ended, its plan worth proving)
        if self.room_travel and self.planner.prove and self.optimal:
            return self.prove(found)
        return found

    def steps_of(self, shown: list[clingo.Symbol]) -> tuple[PlanStep, ...] | str:
        """Return the steps of the model ``shown``, door by door, or why they are none."""
        occurs = sorted(
            (s.arguments[1].number, symbols.symbol_action(s.arguments[0]))
            for s in shown
            if s.name == "occurs" and s.arguments[0].name != "wait"
        )
        if self.room_travel:
            occurs = door_by_door(self.problem, occurs)
        return plan_steps(self.problem, self.planner.actions, occurs)

    def prove(self, found: PlanResult) -> PlanResult:
        """Return ``found`` proved shortest door by door, or the shorter plan found.

        Room to room, the plan is the shortest door by door of those with the fewest
        steps other than moving (or fewer); a plan that does more to pass fewer doors
        (setting a thing down on the way to carry another, opening a closed door
        rather than going round) is only found door by door. This check looks at the
        horizons from the lower bound up to one step short of ``found``, by the same
        deadline; if time runs out first, ``found`` stands unproved.
        """
        check = Search(self.planner, self.problem, door_by_door_within=self)
        check.max_horizon = len(found.steps) - 1
        self.planner._use(check.ctl)
        shorter = check.run()
        stats = replace(
            found.stats,
            time_s=self.planner.clock() - self.start,
            ground_s=self.ground_s + check.ground_s,
            solve_s=self.solve_s + check.solve_s,
        )
        if shorter.solved:
            return replace(shorter, stats=replace(stats, optimal=True, proved_shortest=True))
        proved = shorter.status is PlanStatus.UNSOLVABLE
        return replace(found, stats=replace(
            stats, optimal=stats.optimal or proved, proved_shortest=proved))

    def shortest_room_to_room(self) -> bool:
        """Return whether the room-to-room plan is shortest door by door too: no plan at
        any horizon passes fewer doors, and the robot has a hand for every thing it
        moves (else setting one down on the way, which room to room never does, may
        make a shorter plan: travel.lp)."""
        hands = len(self.problem.domains.get(Kind.GRIPPER, ()))
        return self.room_proved and hands >= things_moved(self.problem)

    def stopped(self) -> PlanResult:
        interrupted = self.planner._interrupted.is_set()
        limit = self.planner.time_limit_s
        if interrupted:
            message = "planning was interrupted"
        elif self.budget.exhausted is Exhausted.MEMORY:
            message = (
                f"this task is too big to plan in the memory I may use (I got to "
                f"{self.horizon} of at least {self.bound} steps); ask for fewer things at once"
            )
        elif self.budget.exhausted is Exhausted.TIME and self.horizon < self.bound:
            message = (
                f"this task is too big to plan within {limit:g} s (I got to {self.horizon}"
                f" of at least {self.bound} steps); ask for fewer things at once"
            )
        else:
            message = f"I found no plan of up to {self.horizon} steps within {limit:g} s"
        return self.result(PlanStatus.TIMEOUT, explanation=message, interrupted=interrupted)

    def too_long(self) -> str:
        return (
            f"this task takes at least {self.bound} steps, and I plan at most "
            f"{self.max_horizon} at a time; ask for fewer things at once"
        )

    def result(
        self,
        status: PlanStatus,
        steps: tuple[PlanStep, ...] = (),
        explanation: str = "",
        interrupted: bool = False,
    ) -> PlanResult:
        try:
            lp = self.ctl.statistics["problem"]["lp"]
        except (KeyError, RuntimeError):
            lp = {}
        stats = PlanStats(
            time_s=self.planner.clock() - self.start,
            ground_s=self.ground_s,
            solve_s=self.solve_s,
            horizon=self.horizon,
            atoms=int(lp.get("atoms", 0)),
            rules=int(lp.get("rules", 0)),
            interrupted=interrupted,
            room_travel=self.room_travel,
            optimal=self.optimal and (not self.room_travel or self.shortest_room_to_room()),
            # door by door, the first plan is found at the first horizon that has one
            # (anytime, only if it is no longer than the horizon step by step was cut at)
            proved_shortest=status is PlanStatus.SOLVED and not self.room_travel and self.optimal,
        )
        return PlanResult(
            status=status,
            steps=steps,
            assumptions=self.problem.new_assumptions,
            explanation=explanation,
            stats=stats,
        )
