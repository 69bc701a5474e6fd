"""Door distances between the rooms of a problem, for the search-control rules.

``dist(A,B,D)`` (doors closed or open: a lower bound whatever is opened later) feeds
the lower bound on the steps left; ``hop(R,T,Next)`` (open doors only) fixes one
shortest way from each room to each other, so the solver never tries the others.
Room to room (travel.lp), ``route(A,B,D)`` gives each trip's doors through open ones,
and ``router`` turns a trip back into the moveIns along that fixed way.
"""

from __future__ import annotations

from collections.abc import Callable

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


def router(problem: Problem) -> Callable[[str, str], list[tuple[str, str, str]]]:
    """Return ``route(start, target)``: the (door, from room, into room) passes of the
    way ``shortest_hops`` fixes through open doors ([] if there is none)."""
    following = {(room, goal): nxt for room, goal, nxt in shortest_hops(problem)}
    doors = {
        (str(a.args[1]), str(a.args[2])): str(a.args[0])
        for a in problem.init
        if isinstance(a, Fact) and a.pred is Pred.DOOR
        and Fact(Pred.OPEN, (a.args[0],)) in problem.init
    }

    def route(start: str, target: str) -> list[tuple[str, str, str]]:
        passes, room = [], start
        while room != target:
            nxt = following.get((room, target))
            if nxt is None:
                return []
            passes.append((doors[(room, nxt)], room, nxt))
            room = nxt
        return passes

    return route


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
