"""The order in which the anytime search reaches the goals (asp/serial.py).

Goal by goal, each goal gets the fewest steps from where the steps for those before
it end, so the plan is only as good as the order. In the order the person said them,
a robot fetched a lemon for a far room first and came back later for the banana on
the same counter, for the person beside where it started. So, where the person set
no order and named no places on the way, the rows go in the order of three whose
trips (from where the last one ends to a candidate's thing, and on to where it goes,
fewest doors) add up to the fewest doors: as said, nearest trip first, or nearest
thing first. (On benchmarks/hard_plan_bench.py seeds 36-47 and 60-71, 897 steps in
all against 927 as said, none longer. The best of every order by that count made
plans longer on the dev seeds, 455 steps to 442: it is a rough count, and the
search does better by its plans than by it.)
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from asp.atoms import Assumed, Atom, fact_of
from asp.initial_state import Problem, Requirement
from asp.routes import distances
from kb.facts import Fact, Pred
from kb.frames import ROBOT

_FAR = 1_000
"""Doors counted for a room no door leads to (or a thing nowhere known)."""

Doors = Mapping[str, Mapping[str, int]]


def serial_order(problem: Problem, said: list[int]) -> list[int]:
    """Return the goal rows in the order to reach them: ``said`` (the rows in turn,
    the robot's own place last) where the person ordered them or named places to
    pass, else the order of fewest doors of those above (the robot's place still last)."""
    if problem.goal.order or problem.goal.waypoints:
        return said
    rooms = _rooms(problem.init)
    doors = distances(problem, open_only=False)
    here = rooms.get(ROBOT, "")
    robot_rows = [k for k in said if _about_robot(problem.requirements[k])]
    rows = [k for k in said if k not in robot_rows]
    trips = _Trips(problem.requirements, rooms, doors)
    orders = [rows, trips.nearest(rows, here, by_trip=True),
              trips.nearest(rows, here, by_trip=False)]
    # (min keeps the first of equal counts: as said, where that is as good)
    return min(orders, key=lambda order: trips.doors(order, here)) + robot_rows


def _about_robot(requirement: Requirement) -> bool:
    return any(str(fact_of(c).args[0]) == ROBOT for c in requirement.candidates)


def _rooms(init: frozenset[Atom]) -> dict[str, str]:
    """Return the room each thing, person or place is in, or is assumed to be in."""
    facts = [a.fact if isinstance(a, Assumed) else a for a in init]
    rooms = {str(f.args[0]): str(f.args[1]) for f in facts
             if isinstance(f, Fact) and f.pred is Pred.IN_ROOM}
    for f in facts:
        if isinstance(f, Fact) and f.pred in (Pred.IS_PLACED, Pred.IS_NEAR):
            thing, place = str(f.args[0]), str(f.args[1])
            if thing not in rooms and place in rooms:
                rooms[thing] = rooms[place]
    for f in facts:  # a thing in a hand is where the robot is
        if isinstance(f, Fact) and f.pred is Pred.IN_HAND and ROBOT in rooms:
            rooms[str(f.args[0])] = rooms[ROBOT]
    return rooms


class _Trips:
    """The trip each goal row takes from a room, in doors."""

    def __init__(self, requirements: Sequence[Requirement], rooms: Mapping[str, str],
                 doors: Doors) -> None:
        self.requirements = requirements
        self.rooms = rooms
        self.distance = doors

    def nearest(self, rows: list[int], here: str, by_trip: bool) -> list[int]:
        """Return ``rows`` nearest first from ``here``: by the whole trip, or by the
        way to the thing alone; each next from where the one before ends."""
        left, order = list(rows), []
        while left:
            trips = {k: self.trip(k, here) for k in left}
            nearest = min(left, key=lambda k: (trips[k][0 if by_trip else 2], left.index(k)))
            order.append(nearest)
            left.remove(nearest)
            here = trips[nearest][1]
        return order

    def doors(self, order: Sequence[int], here: str) -> int:
        """Return the doors of the trips of ``order`` in turn, from ``here``."""
        total = 0
        for k in order:
            cost, here, _ = self.trip(k, here)
            total += cost
        return total

    def trip(self, k: int, here: str) -> tuple[int, str, int]:
        """Return the fewest doors from ``here`` to a thing of row ``k`` and on to where
        it goes, the room that ends in, and the doors to the thing alone (0, ``here``
        and 0 for a row of no such kind)."""
        best = (_FAR, here, _FAR)
        for candidate in sorted(self.requirements[k].candidates, key=str):
            fact = fact_of(candidate)
            if fact.pred not in (Pred.IS_HELD, Pred.IS_PLACED, Pred.IN_ROOM):
                continue
            thing, target = str(fact.args[0]), str(fact.args[1])
            start = self.rooms.get(thing)
            end = target if fact.pred is Pred.IN_ROOM else self.rooms.get(target)
            if start is None or end is None:
                continue
            to_thing = self.distance.get(here, {}).get(start, _FAR)
            on = self.distance.get(start, {}).get(end, _FAR)
            best = min(best, (to_thing + on, end, to_thing))
        return best if best[0] < _FAR else (0, here, 0)
