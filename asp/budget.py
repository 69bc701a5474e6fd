"""Keeping grounding within the planner's time and memory limits.

clingo's ``interrupt()`` stops a solve, never a ground call: one call that grounds
eighty horizons of a task with sixty things ran for minutes and took 12 GB. So the
planner grounds horizons in chunks and, before each chunk, asks this budget how many
more horizons fit in the time and memory left, judged by what the horizons so far
cost. A chunk that does not fit is not started, and the planner says why.
"""

from __future__ import annotations

import os
import resource
import time
from dataclasses import dataclass
from enum import StrEnum

MEMORY_LIMIT_MB = 1200.0
"""Memory the planner may add to its process (the parser and its models hold about
0.4 GB before that), so a whole `semplan` stays under 2 GB."""

SAFETY = 1.5
"""Horizons grow a little with the step number (more facts can hold later); a chunk
is started only when this many times its predicted cost fits."""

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
    """perf_counter() time by which planning must end."""
    memory_limit_mb: float = MEMORY_LIMIT_MB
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

    def allowed(self, wanted: int) -> int:
        """Return how many of ``wanted`` more horizons fit (0: none; see ``exhausted``)."""
        if wanted <= 0:
            return 0
        left_s = self.deadline - time.perf_counter()
        by_time = _fits(left_s, self.seconds_per_horizon, wanted)
        left_mb = self.memory_limit_mb - (resident_mb() - self.start_mb)
        by_memory = _fits(left_mb, self.mb_per_horizon, wanted)
        if by_memory < 1:
            self.exhausted = Exhausted.MEMORY
        elif by_time < 1:
            self.exhausted = Exhausted.TIME
        return max(0, min(wanted, by_time, by_memory))


def _fits(left: float, per_horizon: float, wanted: int) -> int:
    if left <= 0:
        return 0
    if per_horizon <= 0:
        return wanted  # nothing measured yet: the first chunk teaches the cost
    return int(left / (per_horizon * SAFETY))
