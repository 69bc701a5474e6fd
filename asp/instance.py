"""A planning Problem as the facts of the encoding's input predicates (Symbols).

User words never become program text: every fact goes to clingo as a Symbol made by
asp/symbols.py. What is left out is as much the point as what is put in: places no
shortest plan stands at, and the distances room-to-room travel has no use for.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator

import clingo

from asp import symbols
from asp.actions import Kind, is_rigid
from asp.atoms import Assumed, Atom, fact_of
from asp.initial_state import Problem, Requirement
from asp.routes import distances, door_distances, shortest_hops, ways
from kb.facts import Fact, Pred
from kb.frames import ROBOT

ESTIMATE_FROM = 3
"""Deliveries from which the lower bound on steps left pays for its grounding."""


def deliveries(problem: Problem) -> int:
    """Return how many things must end up held by people or on a given piece of
    furniture: the requirements whose candidates are all things held by one person
    (every candidate needed, or any N of them, as in "give Alex a book"), things on
    one place ("put the cup on the table", "put five pepsis on the dining table"), or
    things into one room ("bring five pepsis to the living room"), which the lower
    bound of control.lp counts."""
    return sum(_delivered(requirement) for requirement in problem.requirements)


def things_moved(problem: Problem) -> int:
    """Return at most how many things a shortest plan holds at once: those the goals
    are about (any N of a choice counted N) and those in hand at the start."""
    about_things = sum(
        requirement.count for requirement in problem.requirements
        if any(str(fact_of(c).args[0]) != ROBOT for c in requirement.candidates)
    )
    held = sum(1 for a in problem.init if isinstance(a, Fact) and a.pred is Pred.IN_HAND)
    return about_things + held


def delivery_rows(problem: Problem) -> int:
    """Return how many goal rows deliver something (see deliveries)."""
    return sum(1 for requirement in problem.requirements if _delivered(requirement))


def _delivered(requirement: Requirement) -> int:
    """Return how many things ``requirement`` delivers (0: it is no delivery)."""
    holders = {
        c.args[1] if isinstance(c, Fact) and c.pred is Pred.IS_HELD else None
        for c in requirement.candidates
    }
    if len(holders) == 1 and None not in holders and holders != {"robot"}:
        return requirement.count
    # "put five pepsis on the dining table": five things onto one place (the bound
    # counts them as deliveries to it), as "put the cup on the table" is one
    # "bring five pepsis to the living room": five things into one room, each put
    # down on a placement there (the bound counts them as deliveries to the room)
    for pred in (Pred.IS_PLACED, Pred.IN_ROOM):
        places = {
            c.args[1] if isinstance(c, Fact) and c.pred is pred and c.args[0] != ROBOT else None
            for c in requirement.candidates
        }
        if len(places) == 1 and None not in places:
            return requirement.count
    return 0


def more_bound(problem: Problem) -> bool:
    """Return whether the problem has what the rest of the lower bound counts
    (asp/encodings/bound.lp): more than one gripper, a goal other than a delivery
    (find, go), a choice of things, or a room no open door leads to."""
    if len(problem.domains.get(Kind.GRIPPER, ())) > 1:
        return True
    for requirement in problem.requirements:
        if not _delivered(requirement) or requirement.count < len(requirement.candidates):
            return True
    start = next((str(f.args[1]) for f in map(fact_of, problem.init)
                  if f.pred is Pred.IN_ROOM and f.args[0] == ROBOT), None)
    reached = distances(problem, open_only=True).get(start or "", {})
    return any(room not in reached for room in problem.domains.get(Kind.ROOM, ()))


def estimates(problem: Problem) -> bool:
    """Return whether the lower bound on steps left is worth grounding at every step
    (control.lp's estimate), not only at the start."""
    return deliveries(problem) >= ESTIMATE_FROM


def instance_facts(
    problem: Problem, actions: Iterable[str], room_travel: bool
) -> Iterator[clingo.Symbol]:
    """Yield the facts of ``problem`` for the encoding (room to room: travel.lp's)."""
    for name in actions:
        yield symbols.predicate("can", symbols.name(name))
    places = stops(problem)
    for kind, ids in problem.domains.items():
        for thing in ids:
            if kind is Kind.PLACE and thing not in places:
                continue
            yield symbols.predicate("dom", kind.value, thing)
    for atom in problem.init:
        symbol = symbols.atom_symbol(atom)
        if is_rigid(atom):
            yield symbols.predicate("fact", symbol)
        else:
            yield symbols.predicate("holds", symbol, 0)
    for room, target, following in shortest_hops(problem):
        yield symbols.predicate("hop", room, target, following)
    if room_travel:
        yield symbols.predicate("room_travel")
        for (start, room), found in ways(problem, trip_rooms(problem, places)).items():
            for number, way in enumerate(found):
                yield symbols.predicate("route", start, room, number, len(way.passes))
                for door in sorted(way.closed):
                    yield symbols.predicate("route_door", start, room, number, door)
    # The bound at the start sets the first horizon worth solving, whatever the goals
    # (finds and goes count too, bound.lp); at every step only with many deliveries.
    yield symbols.predicate("start_bound")
    if estimates(problem):
        yield symbols.predicate("estimate")
    # Room to room a trip is the step of its moveTo: no moveIn to count.
    for start, room, hops in () if room_travel else door_distances(problem):
        yield symbols.predicate("dist", start, room, hops)
    for first, second in problem.twins:
        yield symbols.predicate("twin", first, second)
    for k, requirement in enumerate(problem.requirements):
        yield symbols.predicate("goal", k, requirement.count)
        for candidate in requirement.candidates:
            yield symbols.predicate("cand", k, symbols.atom_symbol(candidate))
    for earlier, later in stated_order(problem):
        yield symbols.predicate("order", earlier, later)
    yield from _waypoints(problem)


def _waypoints(problem: Problem) -> Iterator[clingo.Symbol]:
    """Yield waypoint(V, F) for the places the robot passes in turn (V from 1), the goal
    rows said before each (way_after(V, K): K holds when it is passed) and after it
    (way_before(V, K): K holds only once it is), and after_waypoints(K) for the row
    met only once the robot has passed them all: its own, or where it ends nowhere
    said, the row reached last goal by goal (asp/encodings/visit.lp). A row met
    already is in no order: the robot cannot undo it to do it again in turn."""
    goal = problem.goal
    facts = goal.waypoint_facts()
    if not facts:
        return
    number = _open_rows(problem)
    for v, fact in enumerate(facts):
        yield symbols.predicate("waypoint", v + 1, symbols.atom_symbol(fact))
        after, before = goal.around_waypoint(v)
        for name, rows in (("way_after", after), ("way_before", before)):
            for subject in rows:
                if subject in number:
                    yield symbols.predicate(name, v + 1, number[subject])
    keys = [requirement.key for requirement in problem.requirements]
    last = keys.index(ROBOT) if ROBOT in keys else len(keys) - 1
    yield symbols.predicate("after_waypoints", last)


def _open_rows(problem: Problem) -> dict[str, int]:
    """Return the goal row number of each condition's subject not met at the start."""
    requirements = problem.requirements
    conditions = problem.goal.conditions
    if len(conditions) != len(requirements):
        return {}
    return {
        c.subject: k for k, (c, r) in enumerate(zip(conditions, requirements, strict=True))
        if not r.met(problem.init)
    }


def stated_order(problem: Problem) -> list[tuple[int, int]]:
    """Return the (first, then) pairs of requirement numbers the person put in order
    (asp/encodings/order.lp). A requirement met already orders nothing: the robot
    cannot undo it to do it again in turn."""
    requirements = problem.requirements
    conditions = problem.goal.conditions
    if len(conditions) != len(requirements):
        return []
    number = {c.subject: k for k, c in enumerate(conditions)}
    open_now = {k for k, r in enumerate(requirements) if not r.met(problem.init)}
    return [
        (number[first], number[then])
        for first, then in problem.goal.order
        if {number[first], number[then]} <= open_now
    ]


def stops(problem: Problem) -> frozenset[str]:
    """Return the places worth standing at: people, where the robot stands, and the
    furniture that the task's objects and people are on, near or headed for.

    A moveTo to any other piece of furniture is never part of a shortest plan (a hand
    is freed where something is picked up); leaving them out keeps the grounding small
    (5-15% of the default house's plan times, more in large ones).
    """
    places: set[str] = set(problem.domains.get(Kind.HUMAN, ()))
    facts = [fact_of(a) for a in problem.init]
    facts += [fact_of(c) for r in problem.requirements for c in _ends(problem, r.candidates)]
    facts += problem.goal.waypoint_facts()
    for fact in facts:
        if fact.pred in (Pred.IS_PLACED, Pred.IS_NEAR):
            places.add(str(fact.args[1]))
    places.update(_placements_in(problem, _rooms_to_fill(problem)))
    return frozenset(places)


def trip_rooms(problem: Problem, places: Iterable[str]) -> set[str]:
    """Return the rooms a trip may start or end in (travel.lp): the robot's, those of
    the places worth standing at (``places``; a person's, known or where they are
    assumed to be), and the rooms a goal or a waypoint sends the robot to. (A way
    for every pair of rooms was 1,600 pairs in 40 rooms, most of them never taken,
    and a fifth of the time of a plan there went into passing them to clingo.)"""
    facts = [fact_of(a) for a in problem.init]
    rooms_of: dict[str, set[str]] = {}
    for fact in facts:
        if fact.pred is Pred.IN_ROOM:
            rooms_of.setdefault(str(fact.args[0]), set()).add(str(fact.args[1]))
    wanted = set(places) | {ROBOT}
    for fact in facts:  # a person only assumed near a place is found in its room
        if fact.pred is Pred.IS_NEAR and str(fact.args[0]) in wanted:
            rooms_of.setdefault(str(fact.args[0]), set()).update(
                rooms_of.get(str(fact.args[1]), ()))
    rooms = {room for thing in wanted for room in rooms_of.get(thing, ())}
    ends = [fact_of(c) for r in problem.requirements for c in r.candidates]
    ends += problem.goal.waypoint_facts()
    rooms.update(str(f.args[1]) for f in ends if f.pred is Pred.IN_ROOM and f.args[0] == ROBOT)
    return rooms


def _rooms_to_fill(problem: Problem) -> set[str]:
    """Return the rooms a goal wants a thing in ("put a beer in the living room"): any
    placement there will do, so each is a place to go to."""
    return {
        str(fact.args[1])
        for requirement in problem.requirements
        for fact in map(fact_of, requirement.candidates)
        if fact.pred is Pred.IN_ROOM and fact.args[0] != ROBOT
    }


def _placements_in(problem: Problem, rooms: set[str]) -> set[str]:
    if not rooms:
        return set()
    placements = {
        str(f.args[0]) for f in map(fact_of, problem.init) if f.pred is Pred.PLACEMENT
    }
    return {
        str(f.args[0])
        for f in map(fact_of, problem.init)
        if f.pred is Pred.IN_ROOM and f.args[1] in rooms and f.args[0] in placements
    }


def _ends(problem: Problem, candidates: Iterable[Atom]) -> list[Fact]:
    """Return the goal facts whose places a shortest plan may go to.

    "Find the milk" wants the milk on any placement at all ("find Mary": Mary near any
    place): a shortest plan finds it where it is, or is assumed to be, and never
    carries it to another placement for that goal. So where a goal puts one thing on
    (or near) any of several places and the thing is, or is assumed to be, at some of
    them, only those are places to go to; otherwise all.
    """
    facts = [fact_of(c) for c in candidates if isinstance(c, Fact | Assumed)]
    kinds = {(f.pred, f.args[0]) for f in facts}
    if len(facts) < 2 or len(kinds) != 1:
        return facts
    pred, thing = kinds.pop()
    if pred not in (Pred.IS_PLACED, Pred.IS_NEAR):
        return facts
    where = {
        fact_of(a).args[1]
        for a in problem.init
        if fact_of(a).pred is pred and fact_of(a).args[0] == thing
    }
    kept = [f for f in facts if f.args[1] in where]
    return kept or facts
