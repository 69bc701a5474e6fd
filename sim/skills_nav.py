"""Skills that move the base: moveTo(L, R), moveIn(R2, R1, D), openDoor(D, R).

Paths come from the occupancy grid; the base follows them at a walking pace, and every
tick checks the base against the bodies the grid does not know (a crate in a doorway,
a person who stepped in the way): the robot finds a blocked door by driving into it.
"""

from __future__ import annotations

import math

from kb.robot import SkillStatus, Step
from sim import layout
from sim.engine import TIME_STEP, Sim
from sim.skills_look import survey

SPEED = 0.8
"""m/s along the path."""
TURN_SPEED = 2.0
"""rad/s when turning on the spot."""
ROOM_ENTRY = 0.8
"""How far past a doorway the robot stops when it enters a room."""

Result = tuple[SkillStatus, str]


def move_to(sim: Sim, step: Step) -> Result:
    """moveTo(L, R): go next to furniture or a person L in room R."""
    if len(step.args) != 2:
        return SkillStatus.REFUSED, "moveTo takes a place and a room"
    place, room = step.args
    if sim.world.room(room) is None:
        return SkillStatus.REFUSED, f"{room!r} is no room of this house"
    if sim.room != room:
        return SkillStatus.REFUSED, f"the robot is in {sim.room}, not in {room}"
    if sim.near == place:
        return SkillStatus.SUCCEEDED, f"already at {place}"
    item = sim.world.furniture_by_id(place)
    if item is not None:
        if item.room != room:
            return SkillStatus.REFUSED, f"{place} is in {item.room}, not in {room}"
        return _go_to_furniture(sim, place, room)
    thing = sim.house.things.get(place)
    if thing is not None and thing.kind == "person":
        return _go_to_person(sim, place, room)
    if place in {p.id for p in sim.world.truth.people}:
        return SkillStatus.FAILED, f"{place} is not in the house any more"
    return SkillStatus.REFUSED, f"{place!r} is no furniture or person of this house"


def _go_to_furniture(sim: Sim, place: str, room: str) -> Result:
    item = sim.world.furniture_by_id(place)
    assert item is not None
    grid = sim.nav_grid()
    for side in layout.sides_of(sim.world, item):
        x, y, yaw = layout.approach_pose(side)
        spot = grid.nearest_free((x, y), (room,), within=0.5)
        if spot is None:
            continue
        status, reason = drive(sim, (spot[0], spot[1], yaw), (room,))
        if status is not SkillStatus.SUCCEEDED:
            return status, reason
        sim.near, sim.side = place, side
        sim.arrived(place)
        survey(sim, place)
        return SkillStatus.SUCCEEDED, f"at {place}"
    return SkillStatus.FAILED, f"there is no free floor next to {place} to stand on"


def _go_to_person(sim: Sim, person: str, room: str) -> Result:
    px, py, _ = sim.house.position(person)
    if sim.world.room_at((px, py)) != room:
        return SkillStatus.FAILED, f"{person} is not in {room}"
    grid = sim.nav_grid()
    rx, ry, _ = sim.body.pose
    around = layout.approach_spots((px, py))
    around.sort(key=lambda p: math.dist(p, (rx, ry)))
    for spot in around:
        # Free floor is not enough: a spot boxed in by furniture (between a bed and a
        # nightstand) has no way to it, and another side of the person may have one.
        if grid.free(spot, (room,)) and grid.path((rx, ry), spot, (room,)) is not None:
            yaw = math.atan2(py - spot[1], px - spot[0])
            status, reason = drive(sim, (spot[0], spot[1], yaw), (room,))
            if status is not SkillStatus.SUCCEEDED:
                return status, reason
            sim.near, sim.side = person, None
            sim.arrived(person)
            return SkillStatus.SUCCEEDED, f"next to {person}"
    return SkillStatus.FAILED, f"there is no way to the floor next to {person}"


def move_in(sim: Sim, step: Step) -> Result:
    """moveIn(R2, R1, D): from room R1 through door D into room R2."""
    if len(step.args) != 3:
        return SkillStatus.REFUSED, "moveIn takes the new room, the old room and a door"
    into, out_of, door_id = step.args
    door = sim.world.door(door_id)
    if door is None:
        return SkillStatus.REFUSED, f"{door_id!r} is no door of this house"
    if set(door.rooms) != {into, out_of}:
        return SkillStatus.REFUSED, f"{door_id} does not join {out_of} and {into}"
    if sim.room != out_of:
        return SkillStatus.REFUSED, f"the robot is in {sim.room}, not in {out_of}"
    if not sim.house.door_open[door_id]:
        return SkillStatus.REFUSED, f"{door_id} is closed"
    goal = _beyond(sim, door_id, into, ROOM_ENTRY)
    spot = sim.nav_grid().nearest_free(goal[:2], (into,), within=0.6)
    if spot is None:
        return SkillStatus.FAILED, f"no free floor behind {door_id} in {into}"
    status, reason = drive(sim, (spot[0], spot[1], goal[2]), (out_of, into), door=door_id)
    if status is not SkillStatus.SUCCEEDED:
        return status, reason
    sim.room, sim.near, sim.side = into, None, None
    sim.arrived(into)
    sim.glance()
    return SkillStatus.SUCCEEDED, f"in {into}"


def open_door(sim: Sim, step: Step) -> Result:
    """openDoor(D, R): go to the closed door D from room R and open it."""
    if len(step.args) != 2:
        return SkillStatus.REFUSED, "openDoor takes a door and a room"
    door_id, room = step.args
    door = sim.world.door(door_id)
    if door is None or room not in door.rooms:
        return SkillStatus.REFUSED, f"{door_id!r} is no door of {room}"
    if sim.room != room:
        return SkillStatus.REFUSED, f"the robot is in {sim.room}, not in {room}"
    if sim.house.door_open[door_id]:
        return SkillStatus.SUCCEEDED, f"{door_id} was already open"
    x, y, yaw = _beyond(sim, door_id, room, 0.7)
    spot = sim.nav_grid().nearest_free((x, y), (room,), within=0.6)
    if spot is None:
        return SkillStatus.FAILED, f"no free floor in front of {door_id}"
    status, reason = drive(sim, (spot[0], spot[1], yaw + math.pi), (room,))
    if status is not SkillStatus.SUCCEEDED:
        return status, reason
    sim.near, sim.side = None, None
    sim.house.open_door(door_id)
    sim.tick(60)
    sim.glance()
    return SkillStatus.SUCCEEDED, f"opened {door_id}"


def _beyond(sim: Sim, door_id: str, room: str, distance: float) -> tuple[float, float, float]:
    """Return the pose ``distance`` into ``room`` straight through a door, facing in."""
    door = sim.world.door(door_id)
    target = sim.world.room(room)
    assert door is not None and target is not None
    axis = layout.door_axis(sim.world, door)
    cx, cy = target.centre
    if axis == 0:
        sign = 1.0 if cx > door.at[0] else -1.0
        return (door.at[0] + sign * distance, door.at[1], 0.0 if sign > 0 else math.pi)
    sign = 1.0 if cy > door.at[1] else -1.0
    return (door.at[0], door.at[1] + sign * distance, sign * math.pi / 2)


def drive(
    sim: Sim,
    goal: tuple[float, float, float],
    rooms: tuple[str, ...],
    door: str | None = None,
    *,
    stay_near: bool = False,
) -> Result:
    """Drive the base along a free path to a pose; FAILED if the way is blocked.

    The robot is near nothing once it sets off, unless ``stay_near`` (moving along the
    furniture it stands at).
    """
    x, y, _ = sim.body.pose
    path = sim.nav_grid().path((x, y), goal[:2], rooms)
    if path is None:
        where = f"through {door}" if door else f"in {' and '.join(rooms)}"
        return SkillStatus.FAILED, f"no free path {where} to ({goal[0]:.1f}, {goal[1]:.1f})"
    if not stay_near:
        sim.near, sim.side = None, None
    sim.moving = True
    try:
        for waypoint in path[1:]:
            blocked = _drive_segment(sim, waypoint)
            if blocked is not None:
                if door is not None and blocked.startswith("block_"):
                    return SkillStatus.FAILED, f"{door} is blocked: something stands in the doorway"
                return SkillStatus.FAILED, f"the way is blocked by {blocked}"
        _turn_to(sim, goal[2])
    finally:
        sim.moving = False
    return SkillStatus.SUCCEEDED, "arrived"


def _drive_segment(sim: Sim, waypoint: tuple[float, float]) -> str | None:
    """Turn toward a waypoint and drive to it; return what blocked the base, or None."""
    x, y, _ = sim.body.pose
    distance = math.dist((x, y), waypoint)
    if distance < 1e-6:
        return None
    heading = math.atan2(waypoint[1] - y, waypoint[0] - x)
    _turn_to(sim, heading)
    per_tick = SPEED * TIME_STEP
    ticks = max(1, math.ceil(distance / per_tick))
    for k in range(1, ticks + 1):
        t = k / ticks
        previous = sim.body.pose
        sim.body.set_base((x + (waypoint[0] - x) * t, y + (waypoint[1] - y) * t, heading))
        hit = _collision(sim)
        if hit is not None:
            sim.body.set_base(previous)
            sim.tick()
            return hit
        sim.tick()
    return None


def _turn_to(sim: Sim, yaw: float) -> None:
    x, y, start = sim.body.pose
    delta = (yaw - start + math.pi) % (2 * math.pi) - math.pi
    ticks = max(1, math.ceil(abs(delta) / (TURN_SPEED * TIME_STEP)))
    for k in range(1, ticks + 1):
        sim.body.set_base((x, y, start + delta * k / ticks))
        sim.tick()


def _collision(sim: Sim) -> str | None:
    """Return the id of the block or person the base touches, or None."""
    c, robot = sim.client, sim.body.body
    for door_id, body in sorted(sim.house.blocks.items()):
        if c.getClosestPoints(robot, body, 0.0, linkIndexA=-1):
            return f"block_{door_id}"
    for thing in sim.house.things.values():
        if thing.kind == "person" and c.getClosestPoints(robot, thing.body, 0.0, linkIndexA=-1):
            return thing.id
    return None
