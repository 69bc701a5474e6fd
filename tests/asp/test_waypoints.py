"""Places the robot passes on its way ("go to the kitchen, then come back to me")."""

from __future__ import annotations

import clingo
import pytest
from asp_worlds import two_rooms

from asp.goal_json import goal_to_json
from asp.goals import GoalError, make_goal
from asp.planner import Planner
from asp.request import passed_at, plan_problem
from asp.serial import until_met
from kb.facts import Fact, Pred
from kb.frames import SPEAKER, Action, Frame

THERE_AND_BACK = [Frame(Action.MOVE, goal="kitchen"), Frame(Action.MOVE, goal=SPEAKER, then=True)]


def test_an_earlier_move_is_a_waypoint_of_the_later_one() -> None:
    goal = make_goal(THERE_AND_BACK, two_rooms())
    assert [(w.pred, w.target) for w in goal.waypoints] == [(Pred.IN_ROOM, "kitchen")]
    assert [(c.pred, c.target) for c in goal.conditions] == [(Pred.IS_NEAR, "jamie")]


def test_a_move_before_a_delivery_only_says_where_to_look() -> None:
    frames = [Frame(Action.MOVE, goal="kitchen"), Frame(Action.MOVE, goal="desk"),
              Frame(Action.BRING, object="cup")]
    assert make_goal(frames, two_rooms([("cup1", "cup")])).waypoints == ()


def test_the_plan_goes_there_and_back_though_it_starts_where_it_ends() -> None:
    problem, result = plan_problem(THERE_AND_BACK, two_rooms(), Planner())
    assert result.solved
    assert [s.action for s in result.steps] == ["moveIn", "moveIn", "moveTo"]
    assert passed_at(problem, result.steps) == [1]


def test_waypoints_are_passed_in_turn() -> None:
    frames = [Frame(Action.MOVE, goal="kitchen_table"), Frame(Action.MOVE, goal="desk"),
              Frame(Action.MOVE, goal="fridge", then=True)]
    problem, result = plan_problem(frames, two_rooms(), Planner())
    assert result.solved
    moves = [s.args[0] for s in result.steps if s.action == "moveTo"]
    assert moves == ["kitchen_table", "desk", "fridge"]
    first, second = passed_at(problem, result.steps)
    assert first is not None and second is not None and first < second


def test_the_goal_as_json_lists_the_waypoints_after_the_conditions() -> None:
    problem, result = plan_problem(THERE_AND_BACK, two_rooms(), Planner())
    conditions = goal_to_json(problem.goal, (3,), passed_at(problem, result.steps))["conditions"]
    assert conditions[-1] == {
        "pred": "inRoom", "thing": conditions[-1]["thing"], "target": "kitchen",
        "waypoint": True, "met_from_step": 1,
    }


def test_passing_the_next_waypoint_drops_it_from_the_goal() -> None:
    goal = make_goal(THERE_AND_BACK, two_rooms())
    assert goal.past_waypoint({Fact(Pred.IN_ROOM, ("robot", "study"))}) == goal
    assert goal.past_waypoint({Fact(Pred.IN_ROOM, ("robot", "kitchen"))}).waypoints == ()


def test_only_the_robot_passes_places() -> None:
    goal = make_goal(THERE_AND_BACK, two_rooms())
    with pytest.raises(GoalError):
        type(goal)(goal.wanted, (), waypoints=goal.waypoints)


def test_goal_by_goal_the_robots_goal_waits_for_its_way() -> None:
    def sym(text: str) -> clingo.Symbol:
        return clingo.parse_term(text)

    # the robot is beside Jamie at the start (met at 0), passes the kitchen at 1
    shown = [sym("occurs(moveIn(kitchen,study,door1),1)"),
             sym("occurs(moveIn(study,kitchen,door1),2)"),
             sym("occurs(moveTo(jamie,study),3)"), sym("met(0,0)"), sym("met(0,3)"),
             sym("passed(1,1)"), sym("passed(1,2)"), sym("passed(1,3)"), sym("after_waypoints(0)")]
    assert len(until_met(shown, 3, {0})) == 3


def test_room_to_room_the_robot_goes_there_and_back_too() -> None:
    problem, result = plan_problem(THERE_AND_BACK, two_rooms(), Planner(room_travel_from=1))
    assert result.solved
    assert [s.action for s in result.steps] == ["moveIn", "moveIn", "moveTo"]
    assert passed_at(problem, result.steps) == [1]


def test_a_find_after_a_move_looks_where_the_robot_went() -> None:
    frames = [Frame(Action.MOVE, goal="kitchen"), Frame(Action.FIND, object="cup")]
    [condition] = make_goal(frames, two_rooms([("cup1", "cup")])).conditions
    assert (condition.target, condition.within) == (None, "kitchen")


def test_a_move_said_to_get_a_thing_taken_on_is_no_waypoint() -> None:
    # "go to the kitchen and get a cup, then bring it to me"
    frames = [Frame(Action.MOVE, goal="kitchen"), Frame(Action.GET, object="cup"),
              Frame(Action.BRING, object="cup", goal=SPEAKER, then=True)]
    goal = make_goal(frames, two_rooms([("cup1", "cup")]))
    assert goal.waypoints == ()
    assert [(c.pred, c.target) for c in goal.conditions] == [(Pred.IS_HELD, "jamie")]


def test_a_move_said_to_get_a_thing_kept_is_where_the_robot_ends() -> None:
    frames = [Frame(Action.MOVE, goal="kitchen"), Frame(Action.GET, object="cup")]
    goal = make_goal(frames, two_rooms([("cup1", "cup")]))
    assert (Pred.IN_ROOM, "kitchen") in [(c.pred, c.target) for c in goal.conditions]
