"""Multi-shot incremental planning with clingo (paper section VI).

The encoding (asp/encodings/domain.lp) is added once; instance data goes in as
Symbols through the backend. Horizons are grounded one at a time (``step(t)``,
``check(t)`` with the external ``query(t)``) until the goal holds, so the first plan
found is a shortest one. Which plan comes out depends on the problem alone: every
switch between ways of searching is counted in conflicts and ground atoms, never in
seconds, and the horizons are grounded in chunks of sizes fixed in advance. A
wall-clock limit is the last resort: it and ``interrupt()`` (from any thread) stop a
long search, and never change the plan of a search that ends. Relaxed reachability,
computed while grounding the base program, tells at once when a goal can never hold,
and what is missing. When step by step spends
``EXACT_CONFLICTS`` without a plan, the goals are reached one more at a time instead
(asp/serial.py), so a plan comes in seconds however many goals there are; with many
deliveries and two hands or more (ANYTIME_FROM) that is done from the start.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import replace
from typing import Literal

import clingo

from asp import symbols
from asp.actions import ACTIONS, ROBOT, ActionModel, Atom, Kind, fact_of, is_rigid
from asp.budget import MEMORY_LIMIT_MB, Exhausted, GroundBudget, resident_mb
from asp.encoding import load_domain_program
from asp.explain import explain_unreachable
from asp.initial_state import Problem
from asp.instance import deliveries, delivery_rows, estimates, instance_facts, more_bound
from asp.result import PlanResult, PlanStats, PlanStatus, PlanStep
from asp.routes import router
from asp.serial import configure, one_goal_at_a_time
from kb.facts import Pred

ControlFactory = Callable[[Sequence[str]], clingo.Control]


class _Cut:
    """A solve that ran out of its conflicts before it knew whether a plan exists."""


_CUT = _Cut()


def _make_control(arguments: Sequence[str]) -> clingo.Control:
    # clingo's informational messages ("atom does not occur in any rule head") would
    # go to stderr of a JSON command; they say nothing about a user's request.
    return clingo.Control(list(arguments), logger=lambda _code, _message: None)


WATCH_S = 0.02
"""How often the watchdog looks at the clock: the time limit is kept to about this."""

FIRST_CHUNK = 8
"""Horizons grounded in the first call of skip_to (see there)."""

ROOM_TRAVEL_FROM = 10
"""Rooms from which the robot's trips are planned room to room (asp/encodings/travel.lp).

Door by door, a plan across a large house is long (50 steps for four deliveries in
40 rooms) and proving that no shorter one exists takes minutes; room to room it has
a few steps and clingo's optimisation picks the trips that pass the fewest doors.
Up to this size door-by-door plans are found fast and are shortest outright.
"""

EXACT_CONFLICTS = 2_000
"""Conflicts the step-by-step search may take over all its horizons before the planner
finds a plan one goal at a time instead (anytime): counted in conflicts, not seconds,
so that the plan does not change with the machine's load. One or two goals take a
few hundred; four deliveries with two grippers tens of thousands. (1,000 took 30%
less CPU time on hard_plan_bench.py, but made longer plans where 2,000 proved the
shortest: 17 steps for 14, 25 for 22.)"""

EXACT_WORK = 24_000_000
"""Conflicts times ground atoms the step-by-step search may take (at most
EXACT_CONFLICTS): a conflict costs about in proportion to the program, so in a
program of 40,000 atoms (six goals, or 40 rooms with closed doors) 2,000 conflicts
took 5-8 s and still ended in the plan found goal by goal; 600 take 2 s. Counted in
atoms, like the conflicts, so that the plan does not depend on the machine."""

ANYTIME_FROM = 4
"""Deliveries from which, with two grippers or more (or with one more delivery and
one gripper), the goals are reached one more at a time from the start (anytime),
with no step-by-step search first. With more hands the orders of pickups and
handovers to rule out multiply: on benchmarks/hard_plan_bench.py's dev seeds step
by step found no plan within its conflicts on any of those eleven problems, and the
cut search cost half their time. With one gripper four deliveries go one after
another, and step by step finds the shortest plan in a fraction of a second
(benchmarks/plan_bench.py), where one goal at a time made them up to 5 steps longer."""

ROOM_TRAVEL_DELIVERIES = 3
"""Deliveries from which trips are planned room to room in any house: the orders to
try grow with the count, and room to room they were 1.5-2x faster at four deliveries
(five rooms and 40), with plans of the same lengths (benchmarks/plan_bench.py)."""


def _many_orders(problem: Problem) -> bool:
    """Return whether step by step has too many orders of the deliveries to rule out
    (see ANYTIME_FROM)."""
    hands = len(problem.domains.get(Kind.GRIPPER, ()))
    # (things of one goal row are twins, one order of them as good as any: "put five
    # pepsis on the table" is one row, and goal by goal could not split it)
    return delivery_rows(problem) >= ANYTIME_FROM + (1 if hands < 2 else 0)


class Planner:
    """Plans for Problems; one planner may serve many requests, one at a time."""

    def __init__(
        self,
        actions: Iterable[ActionModel] = ACTIONS.values(),
        *,
        time_limit_s: float = 10.0,
        max_horizon: int = 80,
        room_travel_from: int = ROOM_TRAVEL_FROM,
        prove: bool = False,
        memory_limit_mb: float = MEMORY_LIMIT_MB,
        exact_conflicts: int = EXACT_CONFLICTS,
        control_factory: ControlFactory = _make_control,
        program: str | None = None,
        clock: Callable[[], float] = time.perf_counter,
    ) -> None:
        self.actions = {a.name: a for a in actions}
        self.time_limit_s = time_limit_s
        self.max_horizon = max_horizon
        self.room_travel_from = room_travel_from
        self.prove = prove
        """Check a room-to-room plan door by door (see _Search.prove)."""
        self.memory_limit_mb = memory_limit_mb
        """Memory grounding may add to the process (asp/budget.py)."""
        self.exact_conflicts = exact_conflicts
        """Conflicts step by step before the plan is found one goal at a time (anytime)."""
        self._factory = control_factory
        self.clock = clock
        """Seconds, for the time limit (and the stats) alone: a test passes a slow one."""
        self._program = program if program is not None else load_domain_program()
        self._lock = threading.Lock()
        self._control: clingo.Control | None = None
        self._interrupted = threading.Event()

    def interrupt(self) -> None:
        """Stop the running search soon; thread-safe. The result is TIMEOUT."""
        self._interrupted.set()
        with self._lock:
            if self._control is not None:
                self._control.interrupt()

    def plan(self, problem: Problem) -> PlanResult:
        """Return a shortest plan for ``problem``, or why there is none."""
        self._interrupted.clear()
        search = _Search(self, problem)
        done = threading.Event()
        watchdog = threading.Thread(target=self._watch, args=(search, done), daemon=True)
        self._use(search.ctl)
        watchdog.start()
        try:
            return search.run()
        finally:
            done.set()
            watchdog.join()
            with self._lock:
                self._control = None

    def _use(self, control: clingo.Control) -> None:
        """Make ``control`` the one that interrupt() and the deadline stop."""
        with self._lock:
            self._control = control

    def _watch(self, search: _Search, done: threading.Event) -> None:
        """Interrupt the search at its deadline or on interrupt(), until it ends."""
        while not done.wait(WATCH_S):
            if search.out_of_time():
                # Again and again: an interrupt between two solve calls is lost.
                with self._lock:
                    if self._control is not None:
                        self._control.interrupt()


class _Search:
    def __init__(
        self, planner: Planner, problem: Problem, door_by_door_within: _Search | None = None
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
        self.anytime_first = door_by_door_within is None and _many_orders(problem)
        """Reach the goals one more at a time from the start (see ANYTIME_FROM)."""
        self.bounding = estimates(problem) and not self.anytime_first
        """Ground each horizon's lower bound (state(t), control.lp); without the
        estimate there is none past the start, and its rules only cost grounding
        (goal by goal no horizon is queried whole)."""
        self.bounded: set[int] = set()
        """The horizons whose lower bound (bound_parts) is grounded."""
        self.optimal = True
        # Room to room, the first plan found is one of fewest steps; the solver goes on
        # to the one that passes the fewest doors (models=0: until proved optimal).
        models = "--models=0" if self.room_travel else "--models=1"
        self.ctl = planner._factory(["--warn=none", models])

    # -- the loop -------------------------------------------------------------------

    def run(self) -> PlanResult:
        self.ground_base()
        unmet = self.unmet()
        if unmet:
            message = explain_unreachable(self.problem, unmet, self.reached(), self.planner.actions)
            return self.result(PlanStatus.UNSOLVABLE, explanation=message)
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
            if isinstance(outcome, list):
                return self.solved(outcome)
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

    def reached(self) -> frozenset[Atom]:
        return frozenset(
            symbols.symbol_atom(a.symbol.arguments[0])
            for a in self.ctl.symbolic_atoms.by_signature("reach", 1)
        )

    def solved(self, shown: list[clingo.Symbol]) -> PlanResult:
        occurs = self.door_by_door(sorted(
            (s.arguments[1].number, symbols.symbol_action(s.arguments[0]))
            for s in shown
            if s.name == "occurs" and s.arguments[0].name != "wait"
        ))
        rigid = frozenset(a for a in self.problem.init if is_rigid(a))
        state = self.problem.init
        steps = []
        for t, (name, args) in occurs:
            operator = self.planner.actions[name].ground(args, rigid)
            if not operator.applicable(state):
                missing = ", ".join(sorted(map(str, operator.missing(state))))
                return self.result(
                    PlanStatus.ERROR, explanation=f"internal error: {operator} lacks {missing}"
                )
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
        if not self.problem.goal_met(state):
            return self.result(
                PlanStatus.ERROR, explanation="internal error: the plan misses the goal"
            )
        found = self.result(PlanStatus.SOLVED, steps=tuple(steps))
        if self.room_travel and self.planner.prove and self.optimal:
            return self.prove(found)
        return found

    def prove(self, found: PlanResult) -> PlanResult:
        """Return ``found`` proved shortest door by door, or the shorter plan found.

        Room to room, the plan has the fewest steps other than moving and, among
        those, passes the fewest doors; a plan that does more to pass fewer doors
        (setting a thing down on the way to carry another, opening a closed door
        rather than going round) is only found door by door. This check looks at the
        horizons from the lower bound up to one step short of ``found``, by the same
        deadline; if time runs out first, ``found`` stands unproved.
        """
        check = _Search(self.planner, self.problem, door_by_door_within=self)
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
            return replace(shorter, stats=replace(stats, proved_shortest=True))
        proved = shorter.status is PlanStatus.UNSOLVABLE
        return replace(found, stats=replace(stats, proved_shortest=proved))

    def door_by_door(
        self, occurs: list[tuple[int, tuple[str, tuple[str, ...]]]]
    ) -> list[tuple[int, tuple[str, tuple[str, ...]]]]:
        """Return the steps with every room-to-room trip (goTo, travel) as the moveIns
        (and the moveTo) it stands for, numbered again from 1; the executive only knows
        the actions of asp/actions.py."""
        if not self.room_travel:
            return occurs  # door by door already, numbered from 1
        route = router(self.problem)
        # a trip starts in the room the robot is in: follow it from the start
        here = next(str(f.args[1]) for f in map(fact_of, self.problem.init)
                    if f.pred is Pred.IN_ROOM and f.args[0] == ROBOT)
        steps: list[tuple[str, tuple[str, ...]]] = []
        for _, (name, args) in occurs:
            if name == "moveIn":
                here = args[0]
            if name not in ("goTo", "travel"):
                steps.append((name, args))
                continue
            target = args[-1]
            steps += [("moveIn", (into, room, door)) for door, room, into in route(here, target)]
            if name == "travel":
                steps.append(("moveTo", (args[0], target)))
            here = target
        return list(enumerate(steps, start=1))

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
            optimal=self.optimal,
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
