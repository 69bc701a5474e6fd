"""Many things of one kind to one place are one goal row: planned as one, in full."""

from __future__ import annotations

from asp_worlds import two_rooms

from asp.goals import make_goal
from asp.initial_state import build_problem
from asp.instance import deliveries, delivery_rows
from asp.planner import Planner
from asp.request import plan_frames
from kb.frames import Action, Attr, Frame, Modifier


def _five_on_the_table() -> list[Frame]:
    return [Frame(Action.PUT, object="cup", goal="kitchen_table",
                  modifiers=(Modifier(Attr.NUMBER, "cup", 5),))]


def test_things_put_on_one_place_are_deliveries_to_it() -> None:
    snapshot = two_rooms()
    problem = build_problem(make_goal(_five_on_the_table(), snapshot), snapshot)
    assert deliveries(problem) == 5


def test_they_are_one_goal_row() -> None:
    snapshot = two_rooms()
    problem = build_problem(make_goal(_five_on_the_table(), snapshot), snapshot)
    assert delivery_rows(problem) == 1


def test_five_things_onto_one_place_take_five_trips_not_more() -> None:
    frames = [Frame(Action.PUT, object="cup", goal="desk",
                    modifiers=(Modifier(Attr.NUMBER, "cup", 5),))]
    result = plan_frames(frames, two_rooms(), Planner())
    assert result.solved
    assert [s.action for s in result.steps].count("putdown") == 5
    assert [s.action for s in result.steps].count("pickup") == 5
