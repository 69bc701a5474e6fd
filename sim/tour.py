"""Steps for `semplan sim`: a tour of the house, or steps written as text.

The tour visits every room it can reach over the room/door graph (opening closed doors
on the way) and goes to every placement in each room; each arrival is a look, so the
tour records what is where. Text steps read like plans: ``moveTo(desk, study); ...``.
"""

from __future__ import annotations

import re
from collections import deque

from kb.facts import check_id
from kb.robot import Step
from kb.worldspec import WorldSpec
from sim.layout import SimError

ACTIONS = ("moveTo", "moveIn", "openDoor", "pickup", "putdown", "give", "findObj", "findPerson")
_STEP = re.compile(r"^\s*([A-Za-z]+)\s*\(([^()]*)\)\s*$")


def parse_steps(text: str) -> tuple[Step, ...]:
    """Return the steps in ``a(x, y); b(z)``; raise SimError naming the bad part."""
    steps = []
    for number, part in enumerate((p for p in text.split(";") if p.strip()), start=1):
        match = _STEP.match(part)
        if match is None:
            raise SimError(f"step {number} {part.strip()!r} is not written as action(arg, ...)")
        action, raw_args = match.groups()
        if action not in ACTIONS:
            raise SimError(
                f"step {number}: unknown action {action!r}; actions are {', '.join(ACTIONS)}"
            )
        args = tuple(a.strip() for a in raw_args.split(",") if a.strip())
        for arg in args:
            try:
                check_id(arg)
            except ValueError:
                raise SimError(f"step {number}: {arg!r} is not an id") from None
        steps.append(Step(action, args))
    if not steps:
        raise SimError("no steps given")
    return tuple(steps)


def tour(world: WorldSpec) -> tuple[Step, ...]:
    """Return steps visiting every reachable room and every placement in it, in order."""
    room = world.truth.robot.room
    opened: set[str] = {d.id for d in world.doors if d.open}
    steps: list[Step] = []
    visited: set[str] = set()
    while True:
        visited.add(room)
        steps.extend(Step("moveTo", (f.id, room)) for f in world.furniture_in(room) if f.placement)
        route = _route_to_unvisited(world, room, visited)
        if route is None:
            return tuple(steps)
        for door_id, here, there in route:
            if door_id not in opened:
                steps.append(Step("openDoor", (door_id, here)))
                opened.add(door_id)
            steps.append(Step("moveIn", (there, here, door_id)))
        room = route[-1][2]


def _route_to_unvisited(
    world: WorldSpec, start: str, visited: set[str]
) -> list[tuple[str, str, str]] | None:
    """Return (door, from, to) hops to the nearest unvisited room, or None if none is left."""
    came: dict[str, tuple[str, str, str] | None] = {start: None}
    frontier = deque([start])
    while frontier:
        room = frontier.popleft()
        if room not in visited:
            hops = []
            while (hop := came[room]) is not None:
                hops.append(hop)
                room = hop[1]
            return hops[::-1]
        for door in world.doors_of(room):
            other = door.rooms[1] if door.rooms[0] == room else door.rooms[0]
            if other not in came:
                came[other] = (door.id, room, other)
                frontier.append(other)
    return None
