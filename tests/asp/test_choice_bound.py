"""The lower bound counts a choice's fetching too ("give Mary an apple" and "Jamie too":
one of the same two apples each), and only one trip starts where the robot is."""

from __future__ import annotations

from asp_worlds import fact, two_rooms
from test_lower_bound import bound_at_start
from test_minimality import shortest_length

from asp.request import problem_for
from kb.frames import SPEAKER, Action, Frame

MARY_IN_THE_KITCHEN = two_rooms(
    [("mary", "female", "Mary")],
    [fact("inRoom", "mary", "kitchen"), fact("isNear", "mary", "kitchen_table")],
)
AN_APPLE_EACH = [Frame(Action.GIVE, object="apple", goal="mary"),
                 Frame(Action.GIVE, object="apple", goal=SPEAKER)]


def test_two_people_given_one_of_the_same_assumed_apples_are_an_exact_bound() -> None:
    problem = problem_for(AN_APPLE_EACH, MARY_IN_THE_KITCHEN)
    assert [r.count < len(r.candidates) for r in problem.requirements] == [True, True]
    assert bound_at_start(problem, 100) == shortest_length(problem, limit=16)


def test_only_the_first_fetch_starts_where_the_robot_stands() -> None:
    # the cup and the book lie on the desk beside the robot, Mary is in the kitchen:
    # the first is fetched from here, the second from the kitchen, after a handover
    world = two_rooms(
        [("cup1", "cup"), ("book1", "book"), ("mary", "female", "Mary")],
        [fact("isPlaced", "cup1", "desk"), fact("inRoom", "cup1", "study"),
         fact("graspable", "cup1"), fact("isPlaced", "book1", "desk"),
         fact("inRoom", "book1", "study"), fact("graspable", "book1"),
         fact("inRoom", "mary", "kitchen"), fact("isNear", "mary", "fridge")],
    )
    frames = [Frame(Action.GIVE, object=thing, goal="mary") for thing in ("cup1", "book1")]
    problem = problem_for(frames, world)
    assert bound_at_start(problem, 100) == shortest_length(problem, limit=16)
