"""The lower bound at the start (asp/encodings/control.lp, bound.lp) counts what every
plan must do for goals beyond one-handed deliveries: two hands, finds, a room to end
in, a closed door to open, a choice spread over places; and never more than a
breadth-first search over the operators finds (so plans stay shortest)."""

from __future__ import annotations

import pytest
from asp_worlds import fact, two_rooms
from test_minimality import shortest_length

from asp.initial_state import Problem
from asp.instance import deliveries
from asp.planner import Planner
from asp.request import problem_for
from asp.search import Search
from kb.frames import Action, Attr, Frame, Modifier
from kb.snapshot import KnowledgeSnapshot


def bound_at_start(problem: Problem, room_travel_from: int) -> int:
    """Return the steps the encoding says any plan for ``problem`` needs."""
    search = Search(Planner(room_travel_from=room_travel_from), problem)
    search.ground_base()
    return search.bound_at_start()


def kitchen_things(
    things: list[tuple[str, str, str]], hands: int = 1, door_open: bool = True,
    mary_known: bool = True,
) -> KnowledgeSnapshot:
    """Return two_rooms with ``things`` (id, type, place in the kitchen), Mary at the
    kitchen table (or only assumed there), and ``hands`` grippers."""
    entities = [(thing, kind) for thing, kind, _ in things] + [("mary", "female", "Mary")]
    facts = [fact("empty", f"hand{n}") for n in range(2, hands + 1)]
    near = fact("isNear", "mary", "kitchen_table")
    if mary_known:
        facts += [fact("inRoom", "mary", "kitchen"), near]
    for thing, _, place in things:
        facts += [fact("isPlaced", thing, place), fact("inRoom", thing, "kitchen"),
                  fact("graspable", thing)]
    told = [] if mary_known else [near]
    return two_rooms(entities, facts, assumptions=told, door_open=door_open)  # type: ignore[arg-type]


def planned_at_the_bound(problem: Problem, room_travel_from: int) -> bool:
    """Return whether the plan is as short as breadth-first search finds and was found
    at the first horizon the bound lets the planner try (the bound is exact)."""
    bound = bound_at_start(problem, room_travel_from)
    result = Planner(room_travel_from=room_travel_from).plan(problem)
    return len(result.steps) == shortest_length(problem, limit=20) and (
        result.stats.horizon == bound
    )


COKE, BEER, CUP = (("coke1", "coke", "fridge"), ("beer1", "beer", "fridge"),
                   ("cup1", "cup", "fridge"))
THREE_FOR_MARY = [Frame(Action.GIVE, object=t, goal="mary") for t in ("coke1", "beer1", "cup1")]
BOTH = pytest.mark.parametrize("room_travel_from", [1, 100])


@BOTH
def test_with_two_hands_three_things_take_two_stops_at_the_fridge(room_travel_from: int) -> None:
    problem = problem_for(THREE_FOR_MARY, kitchen_things([COKE, BEER, CUP], hands=2))
    assert planned_at_the_bound(problem, room_travel_from)


@BOTH
def test_the_bound_counts_finding_a_person_asked_for(room_travel_from: int) -> None:
    problem = problem_for([Frame(Action.FIND, object="mary")], kitchen_things([], mary_known=False))
    assert planned_at_the_bound(problem, room_travel_from)


def test_room_to_room_the_bound_counts_the_trip_back_to_the_room_to_end_in() -> None:
    task = [Frame(Action.GIVE, object="coke1", goal="mary"), Frame(Action.MOVE, goal="study")]
    problem = problem_for(task, kitchen_things([COKE]))
    # a trip to the fridge, the pickup, a stop at Mary, the give, back into the study
    assert bound_at_start(problem, 1) == 5
    assert planned_at_the_bound(problem, 1)


def test_the_bound_counts_opening_the_door_to_a_room_to_enter() -> None:
    problem = problem_for([Frame(Action.MOVE, goal="kitchen")], kitchen_things([], door_open=False))
    assert bound_at_start(problem, 100) == 2  # openDoor, moveIn
    assert planned_at_the_bound(problem, 100)


def test_room_to_room_a_trip_opens_the_door_on_its_way() -> None:
    problem = problem_for([Frame(Action.MOVE, goal="kitchen")], kitchen_things([], door_open=False))
    assert bound_at_start(problem, 1) == 1  # the trip, which opens the door it passes
    assert planned_at_the_bound(problem, 1)


@BOTH
def test_a_choice_of_things_on_two_places_counts_a_stop_at_each(room_travel_from: int) -> None:
    cups = [("cup1", "cup", "fridge"), ("cup2", "cup", "kitchen_table")]
    two_cups = [Frame(Action.GIVE, object="cup", goal="jamie",
                      modifiers=(Modifier(Attr.NUMBER, "cup", 2),))]
    problem = problem_for(two_cups, kitchen_things(cups, hands=2))
    assert planned_at_the_bound(problem, room_travel_from)


@BOTH
def test_things_brought_into_a_room_are_counted_as_deliveries_to_it(room_travel_from: int) -> None:
    on_the_desk = [fact("empty", "hand2")]
    for thing in ("coke1", "beer1"):
        on_the_desk += [fact("isPlaced", thing, "desk"), fact("inRoom", thing, "study"),
                        fact("graspable", thing)]
    snapshot = two_rooms([("coke1", "coke"), ("beer1", "beer")], on_the_desk)
    to_the_kitchen = [Frame(Action.BRING, object=t, goal="kitchen") for t in ("coke1", "beer1")]
    problem = problem_for(to_the_kitchen, snapshot)
    assert deliveries(problem) == 2
    assert planned_at_the_bound(problem, room_travel_from)


@BOTH
def test_a_thing_assumed_where_it_is_wanted_counts_only_the_look(room_travel_from: int) -> None:
    snapshot = two_rooms([("cup1", "cup")], [fact("graspable", "cup1")],
                         assumptions=[fact("isPlaced", "cup1", "kitchen_table")])
    cups = [Frame(Action.PUT, object="cup", goal="kitchen_table")]
    problem = problem_for(cups, snapshot)
    # into the kitchen, to the table, a look: no pickup and no putdown
    assert bound_at_start(problem, room_travel_from) <= 3 == shortest_length(problem)


@BOTH
def test_a_choice_of_things_for_a_table_counts_each_putdown(room_travel_from: int) -> None:
    cups = [("cup1", "cup", "fridge"), ("cup2", "cup", "fridge"), ("cup3", "cup", "fridge")]
    two_on_the_table = [Frame(Action.PUT, object="cup", goal="kitchen_table",
                              modifiers=(Modifier(Attr.NUMBER, "cup", 2),))]
    problem = problem_for(two_on_the_table, kitchen_things(cups, hands=2))
    assert planned_at_the_bound(problem, room_travel_from)


@BOTH
def test_with_one_hand_things_brought_into_a_room_take_a_trip_each(room_travel_from: int) -> None:
    to_the_study = [Frame(Action.BRING, object=t, goal="study") for t in ("coke1", "beer1")]
    problem = problem_for(to_the_study, kitchen_things([COKE, BEER]))
    # there and back twice: every pickup and every putdown needs a stop of its own
    assert planned_at_the_bound(problem, room_travel_from)


def test_a_pickup_right_after_a_putdown_at_the_same_table_is_no_extra_stop() -> None:
    things = kitchen_things([COKE, ("cup1", "cup", "kitchen_table")])
    task = [Frame(Action.PUT, object="coke1", goal="kitchen_table"),
            Frame(Action.GIVE, object="cup1", goal="jamie")]
    problem = problem_for(task, things)
    # room to room: a trip to the fridge, the pickup, to the table, the putdown, the
    # cup picked up at once, a trip to Jamie, the give; never more than that
    assert bound_at_start(problem, 1) <= 7
    assert bound_at_start(problem, 100) <= shortest_length(problem) == 9
