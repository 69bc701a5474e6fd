"""Room-to-room trips as the doors they pass (the planner's last step with room travel).

Room to room (asp/encodings/travel.lp), a plan moves the robot with goTo and travel;
the executive and the robot know only the actions of asp/actions.py, so each trip
becomes the openDoors and moveIns through the doors on its way (and the moveTo it
ends with). The encoding chose, trip by trip, one of the ways asp/routes.py gives;
here the ways are chosen again, the fewest steps over all the trips together (a
door one trip opens is open for every later one), so the plan is never longer.
"""

from __future__ import annotations

from asp.actions import ROBOT, fact_of
from asp.initial_state import Problem
from asp.routes import Way, ways
from kb.facts import Pred

Occurs = list[tuple[int, tuple[str, tuple[str, ...]]]]
"""(step, (action, args)) in the order of the steps."""


def door_by_door(problem: Problem, occurs: Occurs) -> Occurs:
    """Return the steps with every room-to-room trip (goTo, travel) as the openDoors
    and moveIns (and the moveTo) it stands for, numbered again from 1."""
    # a trip starts in the room the robot is in: follow it from the start
    here = next(str(f.args[1]) for f in map(fact_of, problem.init)
                if f.pred is Pred.IN_ROOM and f.args[0] == ROBOT)
    ends = {here} | {args[0] for _, (name, args) in occurs if name == "moveIn"}
    table = ways(problem, ends | {args[-1] for _, (name, args) in occurs
                                  if name in ("goTo", "travel")})
    trips: list[tuple[Way, ...]] = []
    for _, (name, args) in occurs:
        if name == "moveIn":
            here = args[0]
        elif name in ("goTo", "travel"):
            trips.append(table.get((here, args[-1]), ()))
            here = args[-1]
    taken = iter(fewest_steps(trips))
    shut = {str(f.args[0]) for f in map(fact_of, problem.init) if f.pred is Pred.DOOR}
    shut -= {str(f.args[0]) for f in map(fact_of, problem.init) if f.pred is Pred.OPEN}
    steps: list[tuple[str, tuple[str, ...]]] = []
    for _, (name, args) in occurs:
        if name == "openDoor":
            shut.discard(args[0])
        if name not in ("goTo", "travel"):
            steps.append((name, args))
            continue
        for door, room, into in next(taken).passes:
            if door in shut:
                steps.append(("openDoor", (door, room)))
                shut.discard(door)
            steps.append(("moveIn", (into, room, door)))
        if name == "travel":
            steps.append(("moveTo", (args[0], args[-1])))
    return list(enumerate(steps, start=1))


def fewest_steps(trips: list[tuple[Way, ...]]) -> list[Way]:
    """Return a way for each trip (from its ways) such that the doors passed and the
    closed ones opened on the way add up to the fewest steps (the first such by the
    order of the ways: the same trips give the same steps)."""
    # the doors opened so far -> (steps, the ways taken): doors once open stay open,
    # so the open doors are all of the state that matters
    best: dict[frozenset[str], tuple[int, list[Way]]] = {frozenset(): (0, [])}
    for options in trips:
        # (a trip with no way fails the check of the steps: asp/plan_steps.py)
        options = options or (Way((), frozenset()),)
        after: dict[frozenset[str], tuple[int, list[Way]]] = {}
        for opened, (steps, taken) in best.items():
            for way in options:
                cost = steps + len(way.passes) + len(way.closed - opened)
                key = opened | way.closed
                if key not in after or cost < after[key][0]:
                    after[key] = (cost, [*taken, way])
        best = after
    return min(best.values(), key=lambda found: found[0])[1] if best else []
