"""Finding in a room, a thing put in a room, and where a person was said to be."""

from __future__ import annotations

from asp_worlds import coke_on, fact, two_rooms

from asp.goals import Condition, make_goal
from asp.planner import Planner
from asp.request import plan_frames, problem_for
from kb.facts import Pred
from kb.frames import Action, Frame
from kb.snapshot import with_strangers

MARY_AT_DESK = (
    [("mary", "female", "Mary")],
    [fact("inRoom", "mary", "study"), fact("isNear", "mary", "desk")],
)


def test_finding_a_thing_in_a_room_looks_only_at_that_rooms_furniture() -> None:
    goal = make_goal([Frame(Action.FIND, object="cup", source="kitchen")], two_rooms())
    assert goal.conditions == (Condition(Pred.IS_PLACED, "cup", None, within="kitchen"),)
    frame = Frame(Action.FIND, object="cup", source="kitchen")
    result = plan_frames([frame], two_rooms(), Planner())
    assert result.solved
    found = [s for s in result.steps if s.action == "findObj"]
    assert found and found[-1].args[1] in ("kitchen_table", "fridge")


def test_a_thing_seen_in_another_room_does_not_answer_a_find_in_this_one() -> None:
    entities, facts = coke_on("desk", "study")
    world = two_rooms(entities, facts)
    result = plan_frames([Frame(Action.FIND, object="coke", source="kitchen")], world, Planner())
    assert result.solved
    assert any(s.action == "findObj" and s.args[1] != "desk" for s in result.steps)


def test_putting_a_thing_in_a_room_puts_it_on_furniture_there() -> None:
    entities, facts = coke_on("desk", "study")
    frame = Frame(Action.PUT, object="coke1", goal="kitchen")
    result = plan_frames([frame], two_rooms(entities, facts), Planner())
    assert result.solved
    assert result.steps[-1].action == "putdown"
    assert result.steps[-1].args[1] in ("kitchen_table", "fridge")


def test_where_a_person_is_said_to_be_outranks_where_she_was_seen() -> None:
    entities, facts = MARY_AT_DESK
    frame = Frame(Action.FIND, object="mary", source="kitchen")
    result = plan_frames([frame], two_rooms(entities, facts), Planner())
    assert result.solved
    looked = [s for s in result.steps if s.action == "findPerson"]
    assert looked and looked[0].args[1] in ("kitchen_table", "fridge")


def test_a_stranger_named_in_a_command_is_a_person_to_look_for() -> None:
    world, ids = with_strangers(two_rooms(), ("peter",))
    assert ids == {"peter": "peter"} and world.is_a("peter", "human")
    result = plan_frames([Frame(Action.BRING, object="coke", goal="peter")], world, Planner())
    assert result.solved
    assert any(s.action == "findPerson" and s.args[0] == "peter" for s in result.steps)


def test_holding_more_things_than_hands_is_refused_at_once() -> None:
    import pytest

    from asp.goals import GoalError
    from kb.frames import Attr, Modifier

    frame = Frame(Action.GET, object="coke", modifiers=(Modifier(Attr.NUMBER, "coke", 2),))
    with pytest.raises(GoalError, match="one hand"):
        make_goal([frame], two_rooms())


def test_the_other_one_is_not_the_thing_taken_from_where_the_command_said() -> None:
    cups = [("cup1", "cup"), ("cup2", "cup")]
    facts = [fact("isPlaced", "cup1", "kitchen_table"), fact("isPlaced", "cup2", "fridge")]
    facts += [fact("graspable", "cup1"), fact("graspable", "cup2")]
    frames = [
        Frame(Action.BRING, object="cup", source="fridge"),
        Frame(Action.PUT, object="cup", goal="desk"),
    ]
    problem = problem_for(frames, two_rooms(cups, facts))
    assert problem.instances["cup"] == ("cup2",)
    assert "cup2" not in problem.instances["cup_2"]


def test_a_find_of_what_is_brought_adds_no_second_thing() -> None:
    frames = [Frame(Action.BRING, object="cup"), Frame(Action.FIND, object="cup", source="kitchen")]
    goal = make_goal(frames, two_rooms())
    assert goal.conditions == (Condition(Pred.IS_HELD, "cup", "jamie"),)
    assert goal.assumptions[0].room == "kitchen"
