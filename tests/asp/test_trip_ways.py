"""Room to room, a trip takes one of the ways asp/routes.py gives, a closed door on it
opened on the way (asp/encodings/travel.lp, asp/trips.py)."""

from __future__ import annotations

from test_closed_doors import BRING_COKE, ring_with_a_closed_shortcut
from test_minimality import CORRIDOR_TASK, corridor_world, shortest_length

from asp.instance import stops, trip_rooms
from asp.planner import Planner
from asp.request import problem_for
from asp.routes import Way, ways
from asp.trips import fewest_steps


def test_a_closed_shortcut_is_a_way_beside_the_long_way_round() -> None:
    problem = problem_for(BRING_COKE, ring_with_a_closed_shortcut())
    found = ways(problem)[("study", "garden")]
    assert sorted((len(w.passes), sorted(w.closed)) for w in found) == [
        (1, ["shortcut"]), (4, [])]


def test_a_way_that_passes_more_doors_and_no_fewer_closed_ones_is_left_out() -> None:
    problem = problem_for(BRING_COKE, ring_with_a_closed_shortcut())
    # through the halls only: one way to each, however many doors are closed elsewhere
    assert len(ways(problem)[("study", "hall2")]) == 1


def test_a_door_opened_by_one_trip_is_open_for_the_next() -> None:
    long_way = Way((("d1", "a", "x"), ("d2", "x", "y"), ("d3", "y", "b")), frozenset())
    shortcut = Way((("c", "a", "b"),), frozenset({"c"}))
    back_long = Way((("d3", "b", "y"), ("d2", "y", "x"), ("d1", "x", "a")), frozenset())
    back_short = Way((("c", "b", "a"),), frozenset({"c"}))
    # there the long way (3) and back through the shortcut (2) is 5; both through it, 3
    assert fewest_steps([(long_way, shortcut), (back_long, back_short)]) == [shortcut, back_short]


def test_room_to_room_a_closed_shortcut_passed_twice_is_opened_once() -> None:
    # the coke in the garden for Jamie in the study: through the shortcut and back
    problem = problem_for(BRING_COKE, ring_with_a_closed_shortcut())
    steps = Planner(room_travel_from=1).plan(problem).steps
    assert [s.action for s in steps].count("openDoor") == 1
    assert len(steps) == shortest_length(problem) == 7


def test_room_to_room_with_fewer_hands_than_things_a_plan_is_not_called_optimal() -> None:
    # setting one thing down on the way to carry the other is shorter (22 steps to 23),
    # and room to room the robot puts things down only where they go
    result = Planner(room_travel_from=1).plan(problem_for(CORRIDOR_TASK, corridor_world(5)))
    assert len(result.steps) == 23
    assert not result.stats.optimal and not result.stats.proved_shortest


def test_room_to_room_a_plan_is_not_called_optimal_past_the_horizons_searched() -> None:
    # 7 steps door by door, 4 room to room: a plan of 5 or 6 room to room could be
    # shorter door by door, and no horizon past 4 was searched
    problem = problem_for(BRING_COKE, ring_with_a_closed_shortcut())
    result = Planner(room_travel_from=1, max_horizon=4).plan(problem)
    assert result.solved and not result.stats.optimal


def test_ways_are_given_only_between_the_rooms_asked_for() -> None:
    problem = problem_for(BRING_COKE, ring_with_a_closed_shortcut())
    assert set(ways(problem, {"study", "garden"})) == {("study", "garden"), ("garden", "study")}


def test_a_trip_ends_only_in_a_room_with_a_place_to_stand_at_or_one_to_go_to() -> None:
    problem = problem_for(BRING_COKE, ring_with_a_closed_shortcut())
    # the robot and Jamie at the desk in the study, the coke on the garden bench
    assert trip_rooms(problem, stops(problem)) == {"study", "garden"}
