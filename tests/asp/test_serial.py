"""Goal by goal (asp/serial.py): what is kept of a model for the next goal's search."""

from __future__ import annotations

import clingo
from asp_worlds import fact

from asp.serial import robot_goal, until_met


def occurs(action: str, t: int) -> clingo.Symbol:
    return clingo.parse_term(f"occurs({action},{t})")


def met(goal: int, t: int) -> clingo.Symbol:
    return clingo.Function("met", [clingo.Number(goal), clingo.Number(t)])


def test_the_steps_kept_end_where_the_goals_first_hold() -> None:
    # Goal 0 holds from step 2 on: the move at step 3 is what a cut-short search left.
    shown = [occurs("pickup(coke1,fridge,hand)", 1), occurs("give(coke1,mary,hand)", 2),
             occurs("moveTo(desk,study)", 3), occurs("wait", 4),
             met(0, 2), met(0, 3), met(0, 4)]
    kept = until_met(shown, 4, {0})
    assert [str(s) for s in kept] == [
        "occurs(pickup(coke1,fridge,hand),1)", "occurs(give(coke1,mary,hand),2)"
    ]


def test_every_goal_reached_so_far_must_hold_where_the_steps_end() -> None:
    shown = [occurs("give(coke1,mary,hand)", 1), occurs("give(cup1,jamie,hand)", 2),
             met(0, 1), met(0, 2), met(1, 2)]
    assert len(until_met(shown, 2, {0, 1})) == 2


def test_looking_ahead_a_pickup_for_a_later_goal_after_the_goal_holds_is_kept() -> None:
    shown = [occurs("give(coke1,mary,left)", 1), occurs("pickup(cup1,bench,left)", 2),
             occurs("moveTo(desk,study)", 3), occurs("wait", 4),
             met(0, 1), met(0, 2), met(0, 3), met(0, 4)]
    kept = until_met(shown, 4, {0}, looked_ahead=True)
    assert [str(s) for s in kept] == [
        "occurs(give(coke1,mary,left),1)", "occurs(pickup(cup1,bench,left),2)"
    ]


def test_looking_ahead_the_steps_kept_end_where_the_goals_still_hold() -> None:
    # the thing put on the bench (goal 0) is taken again at step 3: cut before that
    shown = [occurs("putdown(cup1,bench,left)", 1), occurs("pickup(coke1,bench,left)", 2),
             occurs("pickup(cup1,bench,right)", 3), met(0, 1), met(0, 2)]
    kept = until_met(shown, 3, {0}, looked_ahead=True)
    assert len(kept) == 2


def test_where_the_robot_ends_up_is_a_goal_of_its_own() -> None:
    assert robot_goal([fact("inRoom", "robot", "kitchen")])
    assert not robot_goal([fact("isHeld", "coke1", "mary")])
