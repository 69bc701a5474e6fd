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

Here: the Planner, its limits, and the watchdog that stops a search at its deadline.
The search itself is asp/search.py; reaching the goals one at a time asp/serial.py;
room-to-room trips as doors asp/trips.py; the steps checked against the action
models asp/plan_steps.py.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Iterable, Sequence

import clingo

from asp.actions import ACTIONS, ActionModel
from asp.budget import MEMORY_LIMIT_MB
from asp.encoding import load_domain_program
from asp.initial_state import Problem
from asp.result import PlanResult
from asp.search import Search

ControlFactory = Callable[[Sequence[str]], clingo.Control]


def _make_control(arguments: Sequence[str]) -> clingo.Control:
    # clingo's informational messages ("atom does not occur in any rule head") would
    # go to stderr of a JSON command; they say nothing about a user's request.
    return clingo.Control(list(arguments), logger=lambda _code, _message: None)


WATCH_S = 0.02
"""How often the watchdog looks at the clock: the time limit is kept to about this."""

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
        """Check a room-to-room plan door by door (see Search.prove)."""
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
        search = Search(self, problem)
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

    def _watch(self, search: Search, done: threading.Event) -> None:
        """Interrupt the search at its deadline or on interrupt(), until it ends."""
        while not done.wait(WATCH_S):
            if search.out_of_time():
                # Again and again: an interrupt between two solve calls is lost.
                with self._lock:
                    if self._control is not None:
                        self._control.interrupt()
