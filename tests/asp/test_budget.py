"""The grounding budget: horizons are grounded only while the limits have room."""

from __future__ import annotations

from asp_worlds import two_rooms

from asp.budget import Exhausted, GroundBudget
from asp.planner import Planner
from asp.request import plan_frames
from asp.result import PlanStatus
from kb.frames import Action, Attr, Frame, Modifier


def at(deadline: float) -> GroundBudget:
    """Return a budget on a clock that stands at 0 s."""
    return GroundBudget(deadline=deadline, clock=lambda: 0.0)


def test_nothing_measured_yet_lets_the_first_chunk_through() -> None:
    assert at(5.0).fits(8)


def test_a_chunk_that_fits_in_the_time_left_goes_whole() -> None:
    budget = at(3.5)
    budget.record(horizons=2, seconds=2.0, grown_mb=0.0)  # a second each
    assert budget.fits(3)  # 3.5 s left: three seconds fit, with no margin
    assert budget.exhausted is None


def test_a_chunk_predicted_to_end_past_the_deadline_is_not_started() -> None:
    budget = at(3.5)
    budget.record(horizons=2, seconds=2.0, grown_mb=0.0)
    assert not budget.fits(4)  # never cut to the three that fit: see asp/budget.py
    assert budget.exhausted is Exhausted.TIME


def test_a_chunk_that_does_not_fit_in_memory_stops_the_grounding() -> None:
    budget = GroundBudget(deadline=60.0, memory_limit_mb=100.0, clock=lambda: 0.0)
    budget.record(horizons=1, seconds=0.001, grown_mb=500.0)
    assert not budget.fits(4)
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
