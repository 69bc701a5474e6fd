"""Algorithm 1's problem leaves out the furniture no plan can use (asp/prune.py)."""

from __future__ import annotations

from test_minimality import TASKS, shortest_length, three_rooms

from asp.atoms import Kind
from asp.goals import make_goal
from asp.initial_state import build_problem
from asp.planner import Planner
from asp.request import problem_for


def test_finding_someone_keeps_only_the_places_they_may_be_found_at() -> None:
    # "find Mary" holds next to any place, but only findPerson puts her next to one,
    # where she is assumed to be (the bench); the desk is where the robot stands
    problem = problem_for(TASKS["find mary"], three_rooms())
    assert set(problem.domains[Kind.FURNITURE]) == {"bench", "desk"}


def test_finding_someone_in_the_pruned_house_is_as_short_as_in_the_whole_house() -> None:
    world = three_rooms()
    whole = build_problem(make_goal(TASKS["find mary"], world), world, everything=True)
    problem = problem_for(TASKS["find mary"], world)
    assert len(Planner().plan(problem).steps) == shortest_length(whole)
