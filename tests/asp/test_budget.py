"""The grounding budget: horizons are grounded only while the limits have room."""

from __future__ import annotations

import time

from asp_worlds import two_rooms

from asp.budget import Exhausted, GroundBudget
from asp.planner import Planner
from asp.request import plan_frames
from asp.result import PlanStatus
from kb.frames import Action, Attr, Frame, Modifier


def test_nothing_measured_yet_lets_the_first_chunk_through() -> None:
    budget = GroundBudget(deadline=time.perf_counter() + 5)
    assert budget.allowed(8) == 8


def test_what_horizons_cost_so_far_bounds_how_many_more_are_grounded() -> None:
    budget = GroundBudget(deadline=time.perf_counter() + 3.5)
    budget.record(horizons=2, seconds=2.0, grown_mb=0.0)  # a second each
    assert budget.allowed(10) == 2  # 3.5 s left, a second each, with a margin of 1.5
    assert budget.exhausted is None


def test_a_horizon_that_does_not_fit_in_time_stops_the_grounding() -> None:
    budget = GroundBudget(deadline=time.perf_counter() + 1.0)
    budget.record(horizons=1, seconds=2.0, grown_mb=0.0)
    assert budget.allowed(1) == 0
    assert budget.exhausted is Exhausted.TIME


def test_a_horizon_that_does_not_fit_in_memory_stops_the_grounding() -> None:
    budget = GroundBudget(deadline=time.perf_counter() + 60, memory_limit_mb=100.0)
    budget.record(horizons=1, seconds=0.001, grown_mb=500.0)
    assert budget.allowed(4) == 0
    assert budget.exhausted is Exhausted.MEMORY


def test_a_task_longer_than_the_horizon_is_refused_at_once_with_its_length() -> None:
    frame = Frame(Action.BRING, object="coke", modifiers=(Modifier(Attr.NUMBER, "coke", 3),))
    result = plan_frames([frame], two_rooms(), Planner(max_horizon=8))
    assert result.status is PlanStatus.UNSOLVABLE
    assert "takes at least" in result.explanation
    assert "I plan at most 8 at a time" in result.explanation
    assert result.stats.solve_s == 0.0  # decided from the bound, before any search


def test_the_planner_out_of_memory_says_so_and_stops() -> None:
    planner = Planner(memory_limit_mb=-1.0)  # already spent: not one horizon fits
    result = plan_frames([Frame(Action.BRING, object="coke")], two_rooms(), planner)
    assert result.status is PlanStatus.TIMEOUT
    assert "too big to plan in the memory" in result.explanation
