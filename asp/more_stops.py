"""Room to room, a plan with more steps than moving that passes fewer doors.

Room to room (asp/encodings/travel.lp) the horizon counts the steps other than
moving, and the first horizon with a plan has the one of those that passes the
fewest doors. A plan with one stop more can pass fewer: with things to fetch in one
room and a trip to make, standing at a table twice (once to look, once, later, to
pick up) may save going out and back in (benchmarks/hard_plan_bench.py dev seed 12:
20 steps door by door at the first horizon, 19 at the next). So the search goes on
a few horizons (MORE_STOPS) for a plan shorter door by door than the one found; a
plan of H steps room to room has at least H door by door, so once the horizons
reach one step short of the plan's length, no shorter plan is left to find.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import clingo

from asp.serial import configure

if TYPE_CHECKING:
    from asp.search import Search

MORE_STOPS = 2
"""Horizons past the first with a plan that are searched for a plan shorter door by door."""

MORE_STOPS_CONFLICTS = 300
"""Conflicts that search may take (counted, not timed: the plan does not follow the load)."""

MORE_STOPS_WORK = 24_000_000
"""Conflicts times ground atoms it may take (at most MORE_STOPS_CONFLICTS): a conflict
costs about in proportion to the program (as search.EXACT_WORK)."""


def fewer_doors(search: Search, shown: list[clingo.Symbol]) -> tuple[list[clingo.Symbol], bool]:
    """Return the shown atoms of the plan shortest door by door over the horizons from
    ``search.horizon`` to MORE_STOPS more (``shown`` if none is shorter), and whether
    no plan is shorter than it at any horizon (the horizons reach one step short of
    its length)."""
    if not search.cost or not search.optimal:
        return shown, False  # (cut short: the best plan of its own horizon is unknown)
    length = search.cost[0]
    if length - 1 <= search.horizon:
        return shown, True  # every plan of fewer steps door by door was in the search
    target = min(length - 1, search.horizon + MORE_STOPS, search.max_horizon)
    if target <= search.horizon:
        return shown, False
    cost = list(search.cost)
    search.found_at = search.horizon
    search.ctl.release_external(clingo.Function("query", [clingo.Number(search.horizon)]))
    if not search.add_horizons(target - search.horizon):
        return shown, False
    search.ctl.assign_external(clingo.Function("query", [clingo.Number(target)]), True)
    # only plans shorter door by door than the one found (waits fill the horizons)
    configure(search.ctl, opt_mode=f"opt,{length - 1}")
    try:
        atoms = max(1, len(search.ctl.symbolic_atoms))
        outcome = search.solve(max(1, min(MORE_STOPS_CONFLICTS, MORE_STOPS_WORK // atoms)))
    finally:
        configure(search.ctl, opt_mode="opt")
    if isinstance(outcome, list) and outcome:
        search.found_at = target
        return outcome, search.optimal and target >= search.cost[0] - 1
    search.cost, search.optimal = cost, True
    return shown, outcome is False and target >= length - 1
