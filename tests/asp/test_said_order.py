"""Among equally short plans, the planner meets the goals in the order they were said."""

from __future__ import annotations

from asp_worlds import fact, two_rooms

from asp.planner import Planner
from asp.request import plan_frames, problem_for
from asp.said_order import said_order
from kb.frames import Action, Frame

# a coke on the kitchen table and a pepsi on the fridge: either can be brought first,
# in plans of the same length
THINGS = [("coke1", "coke"), ("pepsi1", "pepsi")]
WHERE = [
    fact("isPlaced", "coke1", "kitchen_table"), fact("inRoom", "coke1", "kitchen"),
    fact("graspable", "coke1"),
    fact("isPlaced", "pepsi1", "fridge"), fact("inRoom", "pepsi1", "kitchen"),
    fact("graspable", "pepsi1"),
]


def _handed(*kinds: str) -> list[str]:
    frames = [Frame(Action.BRING, object=kind) for kind in kinds]
    result = plan_frames(frames, two_rooms(THINGS, WHERE), Planner())
    assert result.solved and len(result.steps) == 12
    return [step.args[0] for step in result.steps if step.action == "give"]


def test_the_coke_said_first_is_handed_over_first() -> None:
    assert _handed("coke", "pepsi") == ["coke1", "pepsi1"]


def test_the_pepsi_said_first_is_handed_over_first() -> None:
    assert _handed("pepsi", "coke") == ["pepsi1", "coke1"]



def test_where_the_robot_ends_is_in_no_order_said() -> None:
    frames = [Frame(Action.BRING, object="coke"), Frame(Action.MOVE, goal="kitchen")]
    assert said_order(problem_for(frames, two_rooms(THINGS, WHERE))) == []
