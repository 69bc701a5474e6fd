"""A plan not proved shortest loses the steps it does without (asp/shorten.py)."""

from __future__ import annotations

from asp_worlds import coke_on, two_rooms

from asp.plan_steps import plan_steps
from asp.planner import Planner
from asp.request import problem_for
from asp.shorten import shortened
from kb.frames import SPEAKER, Action, Frame


def test_a_walk_there_and_back_for_nothing_goes() -> None:
    entities, facts = coke_on("kitchen_table", "kitchen")
    problem = problem_for([Frame(Action.BRING, object="coke1", goal=SPEAKER)],
                          two_rooms(entities, facts))
    there, back = ("kitchen", "study", "door1"), ("study", "kitchen", "door1")
    walk = [("moveIn", there), ("moveIn", back), ("moveIn", there),
            ("moveTo", ("kitchen_table", "kitchen")),
            ("pickup", ("coke1", "kitchen_table", "hand")), ("moveIn", back),
            ("moveTo", ("jamie", "study")), ("give", ("coke1", "jamie", "hand"))]
    actions = Planner().actions
    steps = plan_steps(problem, actions, list(enumerate(walk, start=1)))
    assert isinstance(steps, tuple)
    assert shortened(problem, actions, steps) == walk[2:]
