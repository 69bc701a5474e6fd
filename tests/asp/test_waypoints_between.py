"""A move said between later steps is a place the robot passes, in the order said."""

from __future__ import annotations

import pytest
from asp_worlds import fact, two_rooms

from asp.goals import make_goal
from asp.planner import Planner
from asp.request import passed_at, plan_problem
from asp.run.report import goal_text
from kb.facts import Fact, Pred
from kb.frames import SPEAKER, Action, Frame

# Mary in the kitchen, a cup on the kitchen table and a book on the fridge; the robot
# and Jamie (the speaker) at the desk in the study.
KITCHEN_THINGS = two_rooms(
    [("mary", "female", "Mary"), ("cup1", "cup"), ("book1", "book")],
    [fact("inRoom", "mary", "kitchen"), fact("isNear", "mary", "fridge"),
     fact("isPlaced", "cup1", "kitchen_table"), fact("inRoom", "cup1", "kitchen"),
     fact("graspable", "cup1"), fact("isPlaced", "book1", "fridge"),
     fact("inRoom", "book1", "kitchen"), fact("graspable", "book1")],
)

BACK_BETWEEN = [
    Frame(Action.BRING, object="cup1", goal="mary"),
    Frame(Action.MOVE, goal=SPEAKER, then=True),
    Frame(Action.PUT, object="book1", goal="kitchen_table", then=True),
]
"""Give Mary the cup, then come back to me, then put the book on the kitchen table."""


def _first(steps: list[tuple[str, tuple[str, ...]]], action: str, *args: str) -> int:
    return next(t for t, (name, given) in enumerate(steps, 1)
                if name == action and given[: len(args)] == args)


def test_a_move_between_two_tasks_is_a_waypoint_between_them() -> None:
    goal = make_goal(BACK_BETWEEN, KITCHEN_THINGS)
    assert [(w.pred, w.target) for w in goal.waypoints] == [(Pred.IS_NEAR, "jamie")]
    assert goal.around_waypoint(0) == (("cup1",), ("book1",))
    assert all(c.subject != "robot" for c in goal.conditions)


def test_a_move_before_a_task_said_at_once_only_says_where_to_look() -> None:
    frames = [Frame(Action.MOVE, goal="kitchen"), Frame(Action.PUT, object="book1",
                                                         goal="desk", then=False)]
    assert make_goal(frames, KITCHEN_THINGS).waypoints == ()


@pytest.mark.parametrize("conflicts", [None, 0], ids=["step by step", "goal by goal"])
def test_the_plan_comes_back_between_the_handover_and_the_put(conflicts: int | None) -> None:
    planner = Planner() if conflicts is None else Planner(exact_conflicts=conflicts)
    problem, result = plan_problem(BACK_BETWEEN, KITCHEN_THINGS, planner)
    assert result.solved
    steps = [(s.action, s.args) for s in result.steps]
    back = _first(steps, "moveTo", "jamie")
    assert _first(steps, "give", "cup1", "mary") < back < _first(steps, "putdown", "book1")
    # standing beside Jamie at the start is not passing him: the cup comes first
    assert passed_at(problem, result.steps) == [back]


def test_the_place_said_before_a_find_is_passed_first() -> None:
    frames = [Frame(Action.MOVE, goal="kitchen"),
              Frame(Action.FIND, object="mary", source="kitchen", then=True)]
    problem, result = plan_problem(frames, KITCHEN_THINGS, Planner())
    assert [(w.pred, w.target) for w in problem.goal.waypoints] == [(Pred.IN_ROOM, "kitchen")]
    assert result.solved and passed_at(problem, result.steps) == [1]


def test_the_robot_stays_on_its_way_until_what_was_said_before_is_done() -> None:
    goal = make_goal(BACK_BETWEEN, KITCHEN_THINGS)
    beside_jamie = {Fact(Pred.IS_NEAR, ("robot", "jamie"))}
    assert goal.past_waypoint(beside_jamie, met=()) == goal
    assert goal.past_waypoint(beside_jamie, met=("cup1",)).waypoints == ()


def test_the_goal_in_words_keeps_the_order_said() -> None:
    goal = make_goal(BACK_BETWEEN, KITCHEN_THINGS)
    text = goal_text(goal, lambda thing: thing.replace("_", " "))
    assert text == "bring cup1 to mary, then come to you, then put book1 on kitchen table"


def test_a_person_only_assumed_somewhere_is_a_place_on_the_way() -> None:
    frames = [Frame(Action.MOVE, goal="mary"), Frame(Action.MOVE, goal=SPEAKER, then=True)]
    world = two_rooms([("mary", "female", "Mary")])
    problem, result = plan_problem(frames, world, Planner())
    assert result.solved
    steps = [(s.action, s.args) for s in result.steps]
    assert _first(steps, "findPerson", "mary") < _first(steps, "moveTo", "mary")
    assert steps[-1][0] == "moveTo" and steps[-1][1][0] == "jamie"
    assert passed_at(problem, result.steps) == [_first(steps, "moveTo", "mary")]


def test_a_place_on_the_way_the_robot_cannot_reach_is_said_at_once() -> None:
    world = two_rooms([("attic", "room"), ("chest", "cupboard")],
                      [fact("inRoom", "chest", "attic"), fact("placement", "chest")])
    frames = [Frame(Action.MOVE, goal="chest"), Frame(Action.MOVE, goal=SPEAKER, then=True)]
    _, result = plan_problem(frames, world, Planner())
    assert result.status.value == "unsolvable" and result.stats.horizon == 0
    assert "chest" in result.explanation
