"""Door distances between the rooms of a problem, for the search-control rules.

``dist(A,B,D)`` (doors closed or open: a lower bound whatever is opened later) feeds
the lower bound on the steps left; ``hop(R,T,Next)`` (open doors only) fixes one
shortest way from each room to each other, so the solver never tries the others.
Room to room (travel.lp), ``ways`` gives each trip the ways it may take (a closed
door on one is opened as the robot gets to it), and ``trips.py`` turns a trip back
into the openDoors and moveIns along the one taken.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from asp.actions import Kind
from asp.initial_state import Problem
from kb.facts import Fact, Pred


def distances(problem: Problem, open_only: bool) -> dict[str, dict[str, int]]:
    """Return door hops from every room to every room it can reach."""
    links: dict[str, set[str]] = {}
    for atom in problem.init:
        if not isinstance(atom, Fact) or atom.pred is not Pred.DOOR:
            continue
        if not open_only or Fact(Pred.OPEN, (atom.args[0],)) in problem.init:
            links.setdefault(str(atom.args[1]), set()).add(str(atom.args[2]))
    table = {}
    for start in problem.domains.get(Kind.ROOM, ()):
        distance, frontier = {start: 0}, [start]
        while frontier:
            following = []
            for room in frontier:
                for nxt in sorted(links.get(room, ())):
                    if nxt not in distance:
                        distance[nxt] = distance[room] + 1
                        following.append(nxt)
            frontier = following
        table[start] = distance
    return table


def door_distances(problem: Problem, open_only: bool = False) -> list[tuple[str, str, int]]:
    """Return (room, room, doors between them): counting closed doors as open, or
    (``open_only``) through the doors open at the start only."""
    table = distances(problem, open_only)
    return [(a, b, d) for a, row in table.items() for b, d in row.items()]


def shortest_hops(problem: Problem) -> list[tuple[str, str, str]]:
    """Return (room, target, next room): one fixed shortest way through open doors.

    The next room is the first by id among those one door nearer to the target.
    """
    table = distances(problem, open_only=True)
    hops = []
    for target, distance in table.items():
        for room, d in distance.items():
            if d == 0:
                continue
            nearer = sorted(
                n for n in table.get(room, {}) if table[room][n] == 1 and distance.get(n) == d - 1
            )
            hops.append((room, target, nearer[0]))
    return hops


Pass = tuple[str, str, str]
"""(door, from room, into room): one door passed."""


@dataclass(frozen=True)
class Way:
    """One way from a room to another: the doors it passes, and which were closed."""

    passes: tuple[Pass, ...]
    closed: frozenset[str]
    """The doors on it closed at the start: each opened where the robot gets to it,
    unless a trip before opened it."""


MAX_WAYS = 16
"""Ways kept a room pair at most (a house of a tree and a few shortcuts has a handful)."""


def ways(
    problem: Problem, between: Iterable[str] | None = None
) -> dict[tuple[str, str], tuple[Way, ...]]:
    """Return, for each pair of different rooms (of ``between``, where given), the ways
    from one to the other that no other way beats: none both as short and through no
    closed door it does not also pass (the ways of fewest doors, by the closed doors
    they pass).

    Whatever doors are open when a trip starts, one of these is a shortest way for
    it door by door (a closed door costs its openDoor too); and a way beaten so
    opens at most the doors the way beating it leaves closed, each of which a later
    trip can open, when it passes it, for the one step it saved. So a plan that
    takes the best of these each trip is as short as one over every way.
    """
    links: dict[str, list[tuple[str, str]]] = {}
    for atom in sorted(problem.init, key=str):
        if isinstance(atom, Fact) and atom.pred is Pred.DOOR:
            links.setdefault(str(atom.args[1]), []).append((str(atom.args[2]), str(atom.args[0])))
    closed = {
        str(a.args[0]) for a in problem.init
        if isinstance(a, Fact) and a.pred is Pred.DOOR
        and Fact(Pred.OPEN, (a.args[0],)) not in problem.init
    }
    table: dict[tuple[str, str], tuple[Way, ...]] = {}
    ends = set(problem.domains.get(Kind.ROOM, ()) if between is None else between)
    for start in sorted(ends):
        # breadth first, so a way is found after every shorter one: a label (the
        # closed doors passed, the passes) at a room stays unless one found there
        # before passes no closed door it does not
        labels: dict[str, list[Way]] = {start: [Way((), frozenset())]}
        frontier = [(start, labels[start][0])]
        while frontier:
            following = []
            for room, way in frontier:
                for into, door in sorted(links.get(room, ())):
                    shut = way.closed | {door} if door in closed else way.closed
                    there = labels.setdefault(into, [])
                    if len(there) >= MAX_WAYS or any(w.closed <= shut for w in there):
                        continue
                    longer = Way((*way.passes, (door, room, into)), frozenset(shut))
                    there.append(longer)
                    following.append((into, longer))
            frontier = following
        for target, found in labels.items():
            if target != start and target in ends:
                table[(start, target)] = tuple(found)
    return table
