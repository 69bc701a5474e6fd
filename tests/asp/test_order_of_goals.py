"""The order a person states ("bring me the coke, then the pepsi") reaches the plan."""

from __future__ import annotations

from asp_worlds import fact, two_rooms

from asp.goals import make_goal
from asp.initial_state import build_problem
from asp.instance import stated_order
from asp.planner import Planner
from asp.request import plan_frames
from kb.frames import Action, Frame

# a pepsi on the desk beside the robot and Jamie, a coke in the kitchen: the shortest
# plan hands over the pepsi first
THINGS = [("coke1", "coke"), ("pepsi1", "pepsi")]
WHERE = [
    fact("isPlaced", "coke1", "kitchen_table"), fact("inRoom", "coke1", "kitchen"),
    fact("graspable", "coke1"),
    fact("isPlaced", "pepsi1", "desk"), fact("inRoom", "pepsi1", "study"),
    fact("graspable", "pepsi1"),
]
COKE_THEN_PEPSI = [
    Frame(Action.BRING, object="coke"),
    Frame(Action.BRING, object="pepsi", then=True),
]


def _handed(frames: list[Frame]) -> list[str]:
    result = plan_frames(frames, two_rooms(THINGS, WHERE), Planner())
    assert result.solved
    return [step.args[0] for step in result.steps if step.action == "give"]


def test_a_then_orders_the_conditions_of_the_goal() -> None:
    goal = make_goal(COKE_THEN_PEPSI, two_rooms(THINGS, WHERE))
    assert goal.order == (("coke", "pepsi"),)


def test_without_a_then_the_goal_has_no_order() -> None:
    frames = [Frame(Action.BRING, object="coke"), Frame(Action.BRING, object="pepsi")]
    assert make_goal(frames, two_rooms(THINGS, WHERE)).order == ()


def test_the_shortest_plan_hands_over_the_nearer_thing_first() -> None:
    frames = [Frame(Action.BRING, object="coke"), Frame(Action.BRING, object="pepsi")]
    assert _handed(frames) == ["pepsi1", "coke1"]


def test_the_plan_keeps_the_order_the_person_stated() -> None:
    assert _handed(COKE_THEN_PEPSI) == ["coke1", "pepsi1"]


def test_where_the_robot_ends_up_is_not_ordered() -> None:
    frames = [Frame(Action.BRING, object="coke"), Frame(Action.MOVE, goal="kitchen", then=True)]
    assert make_goal(frames, two_rooms(THINGS, WHERE)).order == ()


def test_a_condition_met_already_orders_nothing() -> None:
    frames = [
        Frame(Action.PUT, object="pepsi", goal="desk"),
        Frame(Action.BRING, object="coke", then=True),
    ]
    world = two_rooms(THINGS, WHERE)
    assert stated_order(build_problem(make_goal(frames, world), world)) == []
