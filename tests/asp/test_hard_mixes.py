"""Goal mixes that make the step-by-step search slow: what the planner does instead.

Room to room, a thing is put down only where a goal wants it (travel.lp), and with
many deliveries and two hands the goals are reached one more at a time from the
start (asp/serial.py, ANYTIME_FROM).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import clingo
from asp_worlds import fact
from test_minimality import cups_world, shortest_length

from asp.planner import Planner
from asp.request import problem_for
from asp.serial import goal_by_goal_first
from kb.frames import Action, Frame
from kb.snapshot import Belief, Entity, KnowledgeSnapshot


def putdowns(frames: list[Frame], world: KnowledgeSnapshot, room_travel_from: int) -> set[str]:
    """Return the putdown actions the planner grounds for ``frames`` (as text)."""
    made: list[clingo.Control] = []

    def factory(args: Sequence[str]) -> clingo.Control:
        made.append(clingo.Control(list(args), logger=lambda _code, _message: None))
        return made[-1]

    problem = problem_for(frames, world)
    assert Planner(room_travel_from=room_travel_from, control_factory=factory).plan(problem).solved
    actions = made[0].symbolic_atoms.by_signature("raction", 1)
    return {str(a.symbol.arguments[0]) for a in actions if a.symbol.arguments[0].name == "putdown"}


PUT_AND_GIVE = [Frame(Action.PUT, object="cup1", goal="bench"),
                Frame(Action.GIVE, object="coke1", goal="mary")]


def test_room_to_room_a_thing_is_put_down_only_where_a_goal_wants_it() -> None:
    found = putdowns(PUT_AND_GIVE, cups_world(), room_travel_from=1)
    assert found == {"putdown(cup1,bench,hand)"}


def test_door_by_door_a_thing_may_still_be_put_down_anywhere() -> None:
    found = putdowns(PUT_AND_GIVE, cups_world(), room_travel_from=100)
    assert "putdown(coke1,desk,hand)" in found


def holding_cup2(world: KnowledgeSnapshot) -> KnowledgeSnapshot:
    """Return ``world`` with the robot holding cup2 instead of an empty hand."""
    gone = {fact("empty", "hand"), fact("isPlaced", "cup2", "bench"),
            fact("inRoom", "cup2", "garden")}
    beliefs = {b for b in world.beliefs if b.fact not in gone}
    beliefs |= {Belief(fact("inHand", "cup2", "hand"), 0.0),
                Belief(fact("isHeld", "cup2", "robot"), 0.0)}
    return dataclasses.replace(world, beliefs=frozenset(beliefs))


def test_room_to_room_a_thing_held_at_the_start_may_be_put_down_anywhere() -> None:
    # the hand must be freed to carry the coke: the cup may go on any placement
    world = holding_cup2(cups_world())
    found = putdowns([Frame(Action.BRING, object="coke1")], world, room_travel_from=1)
    assert {"putdown(cup2,desk,hand)", "putdown(cup2,fridge,hand)"} <= found
    problem = problem_for([Frame(Action.BRING, object="coke1")], world)
    assert len(Planner(room_travel_from=1).plan(problem).steps) == shortest_length(problem)


def two_hands_and_a_beer(world: KnowledgeSnapshot) -> KnowledgeSnapshot:
    """Return ``world`` with two grippers and a beer in the fridge."""
    beliefs = {b for b in world.beliefs if b.fact != fact("empty", "hand")}
    beliefs |= {Belief(fact("empty", g), 0.0) for g in ("left", "right")}
    beliefs |= {Belief(f, 0.0) for f in (fact("isPlaced", "beer1", "fridge"),
                                          fact("inRoom", "beer1", "kitchen"),
                                          fact("graspable", "beer1"))}
    entities = dict(world.entities)
    entities["beer1"] = Entity("beer1", "beer")
    return dataclasses.replace(world, beliefs=frozenset(beliefs),
                               entities=type(world.entities)(entities))


FOUR_DELIVERIES = [Frame(Action.GIVE, object="cup1", goal="mary"),
                   Frame(Action.GIVE, object="cup2", goal="jamie"),
                   Frame(Action.BRING, object="coke1"),
                   Frame(Action.GIVE, object="beer1", goal="mary")]


def test_four_deliveries_with_two_hands_get_a_plan_that_reaches_every_goal() -> None:
    problem = problem_for(FOUR_DELIVERIES, two_hands_and_a_beer(cups_world()))
    result = Planner().plan(problem)
    assert result.solved  # solved() checks that the steps reach the goal
    assert {s.args[0] for s in result.steps if s.action == "give"} == {
        "cup1", "cup2", "coke1", "beer1"
    }


def test_four_deliveries_with_two_hands_get_the_same_plan_on_every_run() -> None:
    problem = problem_for(FOUR_DELIVERIES, two_hands_and_a_beer(cups_world()))
    plans = {tuple(map(str, Planner().plan(problem).steps)) for _ in range(3)}
    assert len(plans) == 1


THREE_DELIVERIES = FOUR_DELIVERIES[:3]


def with_rooms(world: KnowledgeSnapshot, count: int) -> KnowledgeSnapshot:
    """Return ``world`` with a corridor of ``count`` more rooms beyond the garden, and
    cup2 on a stool at its end instead of on the bench."""
    entities = dict(world.entities)
    end = f"hall{count - 1}"
    entities["stool"] = Entity("stool", "chair")
    moved = {fact("isPlaced", "cup2", "bench"), fact("inRoom", "cup2", "garden")}
    beliefs = {b for b in world.beliefs if b.fact not in moved}
    beliefs |= {Belief(f, 0.0) for f in (fact("isPlaced", "cup2", "stool"),
                                          fact("inRoom", "cup2", end),
                                          fact("inRoom", "stool", end),
                                          fact("placement", "stool"))}
    for n in range(count):
        entities[f"hall{n}"] = Entity(f"hall{n}", "room")
        entities[f"hall_door{n}"] = Entity(f"hall_door{n}", "door")
        before = "garden" if n == 0 else f"hall{n - 1}"
        beliefs |= {Belief(fact("door", f"hall_door{n}", before, f"hall{n}"), 0.0),
                    Belief(fact("open", f"hall_door{n}"), 0.0)}
    return dataclasses.replace(world, beliefs=frozenset(beliefs),
                               entities=type(world.entities)(entities))


def test_three_deliveries_with_two_hands_in_a_large_house_go_goal_by_goal_from_the_start() -> None:
    problem = problem_for(THREE_DELIVERIES, with_rooms(two_hands_and_a_beer(cups_world()), 8))
    assert goal_by_goal_first(problem)


def test_in_a_small_house_they_are_searched_step_by_step_first() -> None:
    problem = problem_for(THREE_DELIVERIES, two_hands_and_a_beer(cups_world()))
    assert not goal_by_goal_first(problem)


def test_three_deliveries_with_one_hand_are_searched_step_by_step_first() -> None:
    problem = problem_for(THREE_DELIVERIES, with_rooms(cups_world(), 8))
    assert not goal_by_goal_first(problem)
