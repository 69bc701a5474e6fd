"""When step by step takes too long, the planner still returns a plan, one goal at a time.

``Planner(exact_conflicts=0)`` cuts the step-by-step search at its first horizon, so
these tiny worlds take the path a large task takes after 2,000 conflicts.
"""

from __future__ import annotations

import dataclasses

from asp_worlds import fact
from test_minimality import (
    CHOICES,
    CORRIDOR_TASK,
    TASKS,
    corridor_world,
    cups_world,
    shortest_length,
    three_rooms,
)

from asp.instance import stops
from asp.planner import Planner
from asp.request import problem_for
from kb.frames import Action, Frame
from kb.snapshot import Belief


def test_cut_short_a_plan_still_comes_that_reaches_every_goal() -> None:
    problem = problem_for(CHOICES["give mary and jamie a cup, bring the coke"], cups_world())
    result = Planner(exact_conflicts=0).plan(problem)
    assert result.solved  # solved() checks that the steps reach the goal
    assert len(result.steps) >= shortest_length(problem, limit=20)


def test_cut_short_the_same_problem_gets_the_same_plan() -> None:
    problem = problem_for(CHOICES["give mary a cup and jamie a cup"], cups_world())
    plans = {tuple(map(str, Planner(exact_conflicts=0).plan(problem).steps)) for _ in range(3)}
    assert len(plans) == 1


def test_a_one_goal_plan_cut_short_is_still_proved_shortest() -> None:
    # The lower bound is the plan's length: the cut horizon is where the plan ends.
    problem = problem_for(TASKS["give mary the coke"], three_rooms())
    result = Planner(exact_conflicts=0).plan(problem)
    assert len(result.steps) == shortest_length(problem)
    assert result.stats.optimal and result.stats.proved_shortest


def test_a_plan_longer_than_the_cut_horizon_is_not_called_optimal() -> None:
    # One delivery after the other: setting the coke down on the way is shorter (22).
    problem = problem_for(CORRIDOR_TASK, corridor_world(5))
    result = Planner(room_travel_from=100, exact_conflicts=0).plan(problem)
    assert len(result.steps) > 22
    assert not result.stats.optimal and not result.stats.proved_shortest


def test_with_two_grippers_the_plan_is_still_shortest_and_takes_the_first_gripper() -> None:
    world = cups_world()
    beliefs = {b for b in world.beliefs if b.fact != fact("empty", "hand")}
    beliefs |= {Belief(fact("empty", g), 0.0) for g in ("left", "right")}
    world = dataclasses.replace(world, beliefs=frozenset(beliefs))
    frames = [Frame(Action.GIVE, object="cup1", goal="mary"), Frame(Action.BRING, object="coke")]
    problem = problem_for(frames, world)
    result = Planner().plan(problem)
    assert len(result.steps) == shortest_length(problem, limit=20)
    pickups = [s.args[2] for s in result.steps if s.action == "pickup"]
    assert pickups[0] == "left"


def test_finding_someone_goes_only_where_they_are_assumed_to_be() -> None:
    problem = problem_for(TASKS["find mary"], three_rooms())
    places = stops(problem)
    assert "bench" in places  # Mary is assumed near the bench
    assert "kitchen_table" not in places  # nothing of the task is there


def test_putting_things_on_tables_gets_a_shortest_plan_counted_from_its_bound() -> None:
    frames = [
        Frame(Action.PUT, object="cup1", goal="bench"),
        Frame(Action.PUT, object="cup2", goal="desk"),
        Frame(Action.BRING, object="coke"),
    ]
    problem = problem_for(frames, cups_world())
    result = Planner().plan(problem)
    assert len(result.steps) == shortest_length(problem, limit=24)


def test_with_one_hand_a_pickup_right_where_a_thing_was_put_down_is_counted_right() -> None:
    # cup2 waits on the bench where cup1 goes: no move between the putdown and the
    # pickup, which the one-hand bound (a move per pickup and per give) must allow.
    frames = [Frame(Action.PUT, object="cup1", goal="bench"),
              Frame(Action.GIVE, object="cup2", goal="jamie")]
    problem = problem_for(frames, cups_world())
    result = Planner().plan(problem)
    assert len(result.steps) == shortest_length(problem, limit=16)
    # a bound one too high starts a horizon past the plan (which then ends in a wait)
    assert result.stats.horizon == len(result.steps)
