"""The order in which the anytime search reaches the goals (asp/goal_order.py)."""

from __future__ import annotations

from test_minimality import corridor_world

from asp.goal_order import serial_order
from asp.request import problem_for
from kb.frames import Action, Frame

BEER_THEN_COKE = [Frame(Action.GIVE, object="beer1", goal="james"),
                  Frame(Action.GIVE, object="coke1", goal="mary")]


def test_goal_by_goal_the_thing_beside_the_robot_goes_first() -> None:
    # the coke is on the robot's table, the beer five doors on: coke to the far end
    # (10 doors), then back for the beer (5 and 1) is 16 doors; the beer first, 22
    problem = problem_for(BEER_THEN_COKE, corridor_world(5))
    beer, coke = (next(k for k, r in enumerate(problem.requirements) if r.key.startswith(name))
                  for name in ("beer", "coke"))
    assert serial_order(problem, [beer, coke]) == [coke, beer]


def test_goal_by_goal_rows_no_trip_orders_keep_the_order_said() -> None:
    problem = problem_for([Frame(Action.FIND, object="mary"), Frame(Action.FIND, object="james")],
                          corridor_world(2))
    assert serial_order(problem, [0, 1]) == [0, 1]


def test_goal_by_goal_goals_put_in_order_keep_it() -> None:
    beer_then_coke = [BEER_THEN_COKE[0], Frame(Action.GIVE, object="coke1", goal="mary", then=True)]
    problem = problem_for(beer_then_coke, corridor_world(5))
    assert problem.goal.order
    assert serial_order(problem, [0, 1]) == [0, 1]
