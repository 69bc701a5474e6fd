"""Keeping grounding within the planner's time and memory limits.

clingo's ``interrupt()`` stops a solve, never a ground call: one call that grounds
eighty horizons of a task with sixty things ran for minutes and took 12 GB. So the
planner grounds horizons in chunks and, before each chunk, asks this budget whether
it fits in the time and memory left, judged by what the horizons so far cost. A chunk
that does not fit is not started, and the planner says why.

A chunk goes whole or not at all: its size never follows the clock. The solver's
choice among equally short plans follows the order the horizons were grounded in, so
a chunk cut to fit the seconds left (as it once was) gave another plan on a loaded
machine (the deliveries in another order). The limits only ever decide whether a plan
comes, as a last resort, never which one.
"""

from __future__ import annotations

import os
import resource
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from enum import StrEnum

MEMORY_LIMIT_MB = 1200.0
"""Memory the planner may add to its process (the parser and its models hold about
0.4 GB before that), so a whole `semplan` stays under 2 GB."""

MEMORY_SAFETY = 1.5
"""Horizons grow a little with the step number (more facts can hold later); a chunk
is started only when this many times its predicted memory fits (running out of
memory is not a limit to go past a little)."""

_PAGE_MB = os.sysconf("SC_PAGE_SIZE") / 2**20 if hasattr(os, "sysconf") else 4096 / 2**20


class Exhausted(StrEnum):
    """Which limit the next horizons would break."""

    TIME = "time"
    MEMORY = "memory"


def resident_mb() -> float:
    """Return this process's resident memory now, in MB (its peak where /proc is absent)."""
    try:
        with open("/proc/self/statm") as statm:
            return int(statm.read().split()[1]) * _PAGE_MB
    except (OSError, IndexError, ValueError):
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


@dataclass
class GroundBudget:
    """What horizons have cost so far, and how many more the limits allow."""

    deadline: float
    """``clock()`` time by which planning must end."""
    memory_limit_mb: float = MEMORY_LIMIT_MB
    clock: Callable[[], float] = field(default=time.perf_counter, repr=False)
    seconds_per_horizon: float = 0.0
    mb_per_horizon: float = 0.0
    exhausted: Exhausted | None = None

    def __post_init__(self) -> None:
        self.start_mb = resident_mb()

    def record(self, horizons: int, seconds: float, grown_mb: float) -> None:
        """Take in the cost of a ground call that added ``horizons`` horizons."""
        if horizons <= 0:
            return
        # The latest chunk is the best guess for the next: horizons get dearer as
        # they go, never cheaper.
        self.seconds_per_horizon = max(self.seconds_per_horizon, seconds / horizons)
        self.mb_per_horizon = max(self.mb_per_horizon, max(grown_mb, 0.0) / horizons)

    def fits(self, horizons: int) -> bool:
        """Return whether a chunk of ``horizons`` more horizons fits, whole (False: see
        ``exhausted``).

        Time: only a chunk predicted to end past the deadline is refused, where the plan
        would come too late anyway; memory keeps a margin (MEMORY_SAFETY)."""
        if horizons <= 0:
            return False
        left_s = self.deadline - self.clock()
        left_mb = self.memory_limit_mb - (resident_mb() - self.start_mb)
        if left_mb <= 0 or self.mb_per_horizon * MEMORY_SAFETY * horizons > left_mb:
            self.exhausted = Exhausted.MEMORY
        elif left_s <= 0 or self.seconds_per_horizon * horizons > left_s:
            self.exhausted = Exhausted.TIME
        else:
            return True
        return False
