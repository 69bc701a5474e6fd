"""Houses with doors to open: the parts of the house left out, the lower bound's
counts for walled parts (asp/encodings/bound.lp), and doors opened only to pass them.
"""

from __future__ import annotations

import itertools

import pytest
from asp_worlds import coke_on, fact, snapshot, two_rooms
from test_lower_bound import bound_at_start, planned_at_the_bound
from test_minimality import shortest_length, three_rooms

from asp.atoms import Kind
from asp.blocks import rooms_between
from asp.goals import make_goal
from asp.initial_state import build_problem
from asp.planner import Planner
from asp.request import problem_for
from kb.frames import Action, Frame
from kb.snapshot import KnowledgeSnapshot

BRING_COKE = [Frame(Action.BRING, object="coke")]


def links(*pairs: str) -> dict[str, set[str]]:
    """Return the door graph of ``pairs`` ("a-b": a door between rooms a and b)."""
    graph: dict[str, set[str]] = {}
    for pair in pairs:
        a, b = pair.split("-")
        graph.setdefault(a, set()).add(b)
    return graph


def test_a_room_on_a_loop_between_two_rooms_that_matter_stays() -> None:
    # a-b-c-d-a is a loop; e hangs off d
    assert rooms_between(links("a-b", "b-c", "c-d", "d-a", "d-e"), {"a", "b"}) == {
        "a", "b", "c", "d"}


def test_a_branch_off_the_way_between_the_rooms_that_matter_goes() -> None:
    assert rooms_between(links("a-b", "b-c", "b-x", "x-y"), {"a", "c"}) == {"a", "b", "c"}


def with_closet(door_open: bool) -> KnowledgeSnapshot:
    """Return three_rooms with a bare closet off the study (its door open)."""
    entities, facts = coke_on("fridge", "kitchen")
    entities += [("garden", "room"), ("door2", "door"), ("closet", "room"), ("door3", "door")]
    facts += [fact("door", "door2", "kitchen", "garden"), fact("open", "door2"),
              fact("door", "door3", "study", "closet"), fact("open", "door3")]
    return two_rooms(entities, facts, door_open=door_open)  # type: ignore[arg-type]


def test_with_a_door_to_open_the_rooms_off_every_way_are_left_out() -> None:
    world = with_closet(door_open=False)
    problem = problem_for(BRING_COKE, world)
    assert set(problem.domains[Kind.ROOM]) == {"study", "kitchen"}
    whole = build_problem(make_goal(BRING_COKE, world), world, everything=True)
    assert len(Planner().plan(problem).steps) == shortest_length(whole)


def test_finding_a_thing_keeps_only_the_places_it_may_be_found_at() -> None:
    # a cup is assumed on the kitchen table (by its kind); the desk is where the robot is
    task = [Frame(Action.FIND, object="cup")]
    world = three_rooms()
    problem = problem_for(task, world)
    assert set(problem.domains[Kind.FURNITURE]) == {"desk", "kitchen_table"}
    whole = build_problem(make_goal(task, world), world, everything=True)
    assert len(Planner().plan(problem).steps) == shortest_length(whole)


def garden_behind_a_door(things: list[tuple[str, str, str, str]]) -> KnowledgeSnapshot:
    """Return the study, the kitchen (door open) and the garden (door closed), with
    ``things`` (id, type, place, room) and Jamie at the desk; the robot in the study."""
    entities, facts = [], []
    for thing, kind, place, room in things:
        entities.append((thing, kind))
        facts += [fact("isPlaced", thing, place), fact("inRoom", thing, room),
                  fact("graspable", thing)]
    entities += [("garden", "room"), ("door2", "door"), ("bench", "chair")]
    facts += [fact("door", "door2", "kitchen", "garden"), fact("inRoom", "bench", "garden"),
              fact("placement", "bench")]
    return two_rooms(entities, facts)  # type: ignore[arg-type]


def test_the_bound_counts_the_way_into_a_walled_part_and_back_out() -> None:
    # the coke is behind the closed door, the study (where it goes) in front of it
    world = garden_behind_a_door([("coke1", "coke", "bench", "garden")])
    problem = problem_for(BRING_COKE, world)
    # into the kitchen, the opening, in, a stop at the bench, the pickup, out again
    # twice, a stop at Jamie, the give
    assert bound_at_start(problem, 100) == 9
    assert planned_at_the_bound(problem, 100)


def test_room_to_room_a_trip_into_a_walled_part_opens_its_door() -> None:
    world = garden_behind_a_door([("coke1", "coke", "bench", "garden")])
    problem = problem_for(BRING_COKE, world)
    # a trip to the bench (the door opened on the way), the pickup, a trip to Jamie,
    # the give: door by door as short as breadth-first search finds
    assert bound_at_start(problem, 1) == 4
    assert planned_at_the_bound(problem, 1)


def test_room_to_room_a_choice_with_no_candidate_in_reach_is_planned_shortest() -> None:
    # either cup will do; both are behind the closed door
    task = [Frame(Action.BRING, object="cup")]
    world = garden_behind_a_door(
        [("cup1", "cup", "bench", "garden"), ("cup2", "cup", "bench", "garden")]
    )
    problem = problem_for(task, world)
    assert bound_at_start(problem, 100) == 9
    assert planned_at_the_bound(problem, 1)


@pytest.mark.parametrize("room_travel_from", [1, 100])
def test_a_door_is_opened_right_before_it_is_passed(room_travel_from: int) -> None:
    world = garden_behind_a_door([("coke1", "coke", "bench", "garden")])
    steps = Planner(room_travel_from=room_travel_from).plan(problem_for(BRING_COKE, world)).steps
    opened = [n for n, step in enumerate(steps) if step.action == "openDoor"]
    assert opened
    assert all(steps[n + 1].action == "moveIn" and steps[n + 1].args[2] == steps[n].args[0]
               for n in opened)


def ring_with_a_closed_shortcut() -> KnowledgeSnapshot:
    """Return a study joined to the garden by a closed door, and the long way round
    through three open halls; the coke on the garden bench, Jamie at the desk."""
    rooms = ["study", "hall1", "hall2", "hall3", "garden"]
    entities: list[tuple[str, str] | tuple[str, str, str]] = [
        ("robot", "robot"), ("desk", "desk"), ("bench", "chair"), ("coke1", "coke"),
        ("jamie", "male", "Jamie"), ("shortcut", "door"),
        *((room, "room") for room in rooms), *((f"door{n}", "door") for n in range(4)),
    ]
    beliefs = [fact("door", "shortcut", "study", "garden")]
    for n, (a, b) in enumerate(itertools.pairwise(rooms)):
        beliefs += [fact("door", f"door{n}", a, b), fact("open", f"door{n}")]
    beliefs += [
        fact("inRoom", "desk", "study"), fact("placement", "desk"),
        fact("inRoom", "bench", "garden"), fact("placement", "bench"),
        fact("isPlaced", "coke1", "bench"), fact("inRoom", "coke1", "garden"),
        fact("graspable", "coke1"), fact("inRoom", "robot", "study"),
        fact("isNear", "robot", "desk"), fact("empty", "hand"),
        fact("inRoom", "jamie", "study"), fact("isNear", "jamie", "desk"),
    ]
    return snapshot(entities, beliefs, speaker="jamie")


def test_room_to_room_goal_by_goal_the_steps_are_the_fewest_door_by_door() -> None:
    # round the halls: two trips of four doors (12 steps); through the shortcut, 7
    problem = problem_for(BRING_COKE, ring_with_a_closed_shortcut())
    steps = Planner(room_travel_from=1, exact_conflicts=0).plan(problem).steps
    assert len(steps) == shortest_length(problem) == 7
