"""The PDDL export's goal names only what the problem has (asp/pddl.py)."""

from __future__ import annotations

from test_minimality import three_rooms

from asp.pddl import problem_pddl
from asp.request import problem_for
from kb.frames import Action, Frame


def test_a_find_on_places_the_problem_leaves_out_names_only_those_it_keeps() -> None:
    # "find a cup": on any place, but the planner keeps only where one is assumed
    text = problem_pddl(problem_for([Frame(Action.FIND, object="cup")], three_rooms()))
    goal = text[text.index("(:goal"):]
    assert "kitchen_table" in goal
    assert "bench" not in goal
