"""Where everything goes: walls with doorways, approach sides, object and people spots.

Pure geometry over a WorldSpec, no pybullet, so the placement rules are testable on
their own. It refuses what only the simulator can tell (the kb loader checks the rest):
a doorway that does not fit its wall, a placement no robot can reach, a surface too
small for its objects. Positions are deterministic for the world's seed.
"""

from __future__ import annotations

import math
import random
from collections.abc import Callable
from dataclasses import dataclass

from kb import geometry
from kb.worldspec import DoorSpec, FurnitureSpec, ObjectSpec, RoomSpec, WorldSpec
from sim.shapes import object_shape

Point = tuple[float, float]
Rect = geometry.Rect

DOOR_WIDTH = 0.9
WALL_THICKNESS = 0.1
WALL_HEIGHT = 2.0
ROBOT_RADIUS = 0.3
STANDOFF = 0.1
"""Gap between the robot's base and the furniture edge when it stands at a place."""
APPROACH_DEPTH = 2 * ROBOT_RADIUS + 0.15
"""Free floor needed in front of a side for the robot to stand and turn there."""
PERSON_RADIUS = 0.2

PERSON_APPROACH = 0.75
"""How far from a person's centre the robot stops to hand over (centre to centre)."""
REACH_BAND = 0.32
"""How far in from an approachable edge the sim puts objects, so the arm reaches them."""


OBJECT_GAP = 0.06
"""Free space between objects on a surface: room for the gripper's fingers."""


class SimError(ValueError):
    """A world, a script or a request the simulator cannot build or do."""


@dataclass(frozen=True)
class Wall:
    """A wall segment (axis-aligned) as a centre and half extents on the floor."""

    centre: Point
    half: Point


@dataclass(frozen=True)
class Side:
    """One edge of a piece of furniture the robot can stand at."""

    furniture: str
    axis: int
    """0: the edge is x = const (robot faces along x); 1: y = const."""
    sign: int
    """+1 for the high edge, -1 for the low edge."""
    edge: float
    span: tuple[float, float]
    """The edge's extent along the other axis."""

    def point(self, along: float, out: float) -> Point:
        """Return the floor point ``out`` metres off this edge at ``along`` on it."""
        across = self.edge + self.sign * out
        return (across, along) if self.axis == 0 else (along, across)

    @property
    def middle(self) -> float:
        return (self.span[0] + self.span[1]) / 2

    @property
    def facing(self) -> float:
        """Return the yaw of a robot standing at this side and facing the furniture."""
        if self.axis == 0:
            return math.pi if self.sign > 0 else 0.0
        return -math.pi / 2 if self.sign > 0 else math.pi / 2


def walls_of(world: WorldSpec) -> tuple[Wall, ...]:
    """Return the wall segments: every room edge once, with a gap at each door."""
    lines: dict[tuple[int, float], list[tuple[float, float]]] = {}
    for room in world.rooms:
        for axis, bounds, other in ((0, room.x, room.y), (1, room.y, room.x)):
            for const in bounds:
                lines.setdefault((axis, round(const, 6)), []).append(other)
    walls: list[Wall] = []
    for (axis, const), spans in sorted(lines.items()):
        for low, high in _merge(spans):
            gaps = [_door_gap(door, axis, const) for door in world.doors]
            for a, b in _subtract((low, high), [g for g in gaps if g is not None]):
                if b - a < 1e-6:
                    continue
                # Walls overlap at the corners, not into the doorways.
                a -= WALL_THICKNESS / 2 if a == low else 0.0
                b += WALL_THICKNESS / 2 if b == high else 0.0
                along, half_along = (a + b) / 2, (b - a) / 2
                if axis == 0:
                    walls.append(Wall((const, along), (WALL_THICKNESS / 2, half_along)))
                else:
                    walls.append(Wall((along, const), (half_along, WALL_THICKNESS / 2)))
    return tuple(walls)


def _merge(spans: list[tuple[float, float]]) -> list[tuple[float, float]]:
    merged: list[tuple[float, float]] = []
    for low, high in sorted(spans):
        if merged and low <= merged[-1][1] + 1e-6:
            merged[-1] = (merged[-1][0], max(merged[-1][1], high))
        else:
            merged.append((low, high))
    return merged


def _door_gap(door: DoorSpec, axis: int, const: float) -> tuple[float, float] | None:
    if abs(door.at[axis] - const) > 1e-6:
        return None
    along = door.at[1 - axis]
    return (along - DOOR_WIDTH / 2, along + DOOR_WIDTH / 2)


def _subtract(
    span: tuple[float, float], gaps: list[tuple[float, float]]
) -> list[tuple[float, float]]:
    pieces = [span]
    for g_low, g_high in gaps:
        pieces = [
            piece
            for low, high in pieces
            for piece in ((low, min(high, g_low)), (max(low, g_high), high))
            if piece[1] > piece[0]
        ]
    return pieces


def door_axis(world: WorldSpec, door: DoorSpec) -> int:
    """Return 0 if the door is in a wall x = const, 1 if in a wall y = const."""
    a, b = (_rect(_room(world, r)) for r in door.rooms)
    wall = geometry.shared_wall(a, b)
    if wall is None:
        raise SimError(f"door {door.id!r}: rooms {door.rooms[0]} and {door.rooms[1]} do not touch")
    return 0 if wall[0][0] == wall[1][0] else 1


def check_world(world: WorldSpec) -> None:
    """Raise SimError for a house the sim cannot build (the loader checks most of it too).

    A hand-made WorldSpec skips the loader, so the sim checks again what would break it:
    furniture outside its room or overlapping other furniture, and the doorways.
    """
    for index, item in enumerate(world.furniture):
        room = world.room(item.room)
        if room is None or not geometry.inside(item.footprint, (room.x, room.y)):
            raise SimError(f"{item.id} does not fit inside its room {item.room!r}")
        for other in world.furniture[index + 1 :]:
            if geometry.overlaps(item.footprint, other.footprint):
                raise SimError(f"{item.id} and {other.id} overlap")
    check_doors(world)


def check_doors(world: WorldSpec) -> None:
    """Raise SimError if a doorway does not fit in its wall or furniture blocks it."""
    for door in world.doors:
        axis = door_axis(world, door)
        a, b = (_rect(_room(world, r)) for r in door.rooms)
        wall = geometry.shared_wall(a, b)
        assert wall is not None  # door_axis checked it
        low, high = sorted((wall[0][1 - axis], wall[1][1 - axis]))
        along = door.at[1 - axis]
        if along - DOOR_WIDTH / 2 < low - 1e-6 or along + DOOR_WIDTH / 2 > high + 1e-6:
            raise SimError(
                f"door {door.id!r} at {door.at}: a {DOOR_WIDTH} m doorway does not fit "
                f"in the wall between {door.rooms[0]} and {door.rooms[1]}"
            )
        passage = doorway_passage(door, axis)
        for item in world.furniture:
            if geometry.overlaps(passage, item.footprint):
                raise SimError(f"{item.id} stands in front of door {door.id!r} and blocks it")


def doorway_passage(door: DoorSpec, axis: int) -> Rect:
    """Return the floor a robot needs on both sides of a doorway to pass through it."""
    depth, half = ROBOT_RADIUS + 0.2, DOOR_WIDTH / 2
    x, y = door.at
    if axis == 0:
        return ((x - depth, x + depth), (y - half, y + half))
    return ((x - half, x + half), (y - depth, y + depth))


def sides_of(world: WorldSpec, item: FurnitureSpec) -> tuple[Side, ...]:
    """Return the sides of a piece of furniture with free floor in front, best first.

    Best is nearest the room's centre (the side a robot coming in would reach first);
    an empty tuple means no robot can stand next to it.
    """
    room = _rect(_room(world, item.room))
    (x0, x1), (y0, y1) = item.footprint
    candidates = [
        Side(item.id, 0, -1, x0, (y0, y1)),
        Side(item.id, 0, 1, x1, (y0, y1)),
        Side(item.id, 1, -1, y0, (x0, x1)),
        Side(item.id, 1, 1, y1, (x0, x1)),
    ]
    free = [side for side in candidates if _front_is_free(world, room, item, side)]
    centre = _room(world, item.room).centre
    return tuple(sorted(free, key=lambda s: math.dist(s.point(s.middle, APPROACH_DEPTH), centre)))


def _front_is_free(world: WorldSpec, room: Rect, item: FurnitureSpec, side: Side) -> bool:
    low, high = side.span
    shrink = min(0.1, (high - low) / 4)
    near, far = sorted((side.edge, side.edge + side.sign * APPROACH_DEPTH))
    across = (low + shrink, high - shrink)
    front: Rect = ((near, far), across) if side.axis == 0 else (across, (near, far))
    if not geometry.inside(front, room):
        return False
    return not any(
        geometry.overlaps(front, other.footprint) for other in world.furniture if other is not item
    )


def approach_pose(side: Side, along: float | None = None) -> tuple[float, float, float]:
    """Return (x, y, yaw) for the robot standing at a side, facing it."""
    spot = side.point(side.middle if along is None else along, STANDOFF + ROBOT_RADIUS)
    return (spot[0], spot[1], side.facing)


def free_spot(
    world: WorldSpec,
    item: FurnitureSpec,
    radius: float,
    occupied: list[tuple[Point, float]],
    salt: str,
) -> Point:
    """Return a free (x, y) on the furniture for a new object, seeded by world and salt."""
    sides = sides_of(world, item)
    if not sides:
        raise SimError(f"no side of {item.id} a robot can stand at")
    rng = random.Random(f"{world.seed}/{item.id}/{salt}")
    return _free_spot(rng, item, sides, radius, occupied, salt)


def check_buildable(world: WorldSpec) -> None:
    """Raise SimError for a house the sim could not build, without building it.

    What the chat checks before its screen opens: a file the person mistyped is told at
    once, not after the simulator's process has started and failed. The furniture, the
    doors and every object's spot; people are placed as the house is built, and checked then.
    """
    check_world(world)
    object_places(world, [o for o in world.truth.objects if o.held_by is None])


def placement(world: WorldSpec, place: str, object_id: str) -> FurnitureSpec:
    """Return the furniture ``object_id`` is to go on; SimError if nothing can go there."""
    item = world.furniture_by_id(place)
    if item is None:
        raise SimError(f"{object_id} is on {place!r}, which is no furniture")
    if not item.placement:
        raise SimError(f"{object_id} is on {place}, where nothing can be put")
    return item


def object_places(
    world: WorldSpec, objects: list[ObjectSpec]
) -> list[tuple[ObjectSpec, FurnitureSpec, Point]]:
    """Return each object (none held) with its furniture and spot, furniture by furniture."""
    by_place: dict[str, list[ObjectSpec]] = {}
    for obj in objects:
        if obj.on is None:
            raise SimError(f"{obj.id} is neither on furniture nor held by anyone")
        by_place.setdefault(obj.on, []).append(obj)
    places: list[tuple[ObjectSpec, FurnitureSpec, Point]] = []
    for place, group in by_place.items():
        item = placement(world, place, group[0].id)
        spots = object_spots(world, item, group)
        places += [(obj, item, spot) for obj, spot in zip(group, spots, strict=True)]
    return places


def object_spots(world: WorldSpec, item: FurnitureSpec, objects: list[ObjectSpec]) -> list[Point]:
    """Return an (x, y) for each object on this furniture, in order, seeded by the world.

    Objects with ``at`` keep it; the others go in a band along the approachable sides,
    apart from each other. Raise SimError if they do not fit.
    """
    sides = sides_of(world, item)
    if not sides:
        raise SimError(f"{item.id} has objects on it but no side a robot can stand at")
    rng = random.Random(f"{world.seed}/{item.id}")
    placed: list[tuple[Point, float]] = []
    spots: list[Point] = []
    for obj in objects:
        radius = object_shape(obj.type, obj.size).radius
        if obj.at is not None:
            if not geometry.contains(item.footprint, obj.at):
                raise SimError(f"{obj.id} at {obj.at} is not on the surface of {item.id}")
            spot = obj.at
        else:
            spot = _free_spot(rng, item, sides, radius, placed, obj.id)
        placed.append((spot, radius))
        spots.append(spot)
    return spots


def _free_spot(
    rng: random.Random,
    item: FurnitureSpec,
    sides: tuple[Side, ...],
    radius: float,
    placed: list[tuple[Point, float]],
    object_id: str,
) -> Point:
    (x0, x1), (y0, y1) = item.footprint
    margin = radius + 0.03
    for attempt in range(400):
        side = sides[0] if attempt < 200 else sides[attempt % len(sides)]
        low, high = side.span[0] + margin, side.span[1] - margin
        depth = min(REACH_BAND, (x1 - x0 if side.axis == 0 else y1 - y0) / 2)
        if high < low or depth < margin:
            continue
        spot = side.point(rng.uniform(low, high), -rng.uniform(margin, max(margin, depth)))
        if all(math.dist(spot, p) >= radius + r + OBJECT_GAP for p, r in placed):
            return spot
    raise SimError(f"{object_id} does not fit on {item.id}: its surface is full")


def person_spot(
    world: WorldSpec,
    near: str,
    taken: list[Point],
    servable: Callable[[Point], bool] | None = None,
) -> Point:
    """Return where a person near ``near`` (furniture) stands: off a free side, to one end.

    The middle of the best side is left for the robot; ``servable`` (if given) says
    whether the robot can get to a spot beside the person there. Raise SimError if no
    spot is free.
    """
    item = world.furniture_by_id(near)
    if item is None:
        raise SimError(f"no furniture {near!r} for a person to stand near")
    room = _rect(_room(world, item.room))
    for side in reversed(sides_of(world, item)):
        low, high = side.span
        for along in (high - 0.25, low + 0.25, side.middle):
            for out in (0.95, 0.75, 0.55):
                spot = side.point(along, out)
                if (
                    _person_fits(world, room, spot, taken)
                    and nearest_furniture(world, spot) == near
                    and (servable is None or servable(spot))
                ):
                    return spot
    raise SimError(f"no free floor near {near!r} for a person to stand")


def nearest_furniture(world: WorldSpec, spot: Point, within: float = 1.5) -> str | None:
    """Return the furniture whose edge is nearest a floor point (within some metres)."""
    best: tuple[float, str] | None = None
    for item in world.furniture:
        (x0, x1), (y0, y1) = item.footprint
        d = math.hypot(max(x0 - spot[0], 0.0, spot[0] - x1), max(y0 - spot[1], 0.0, spot[1] - y1))
        if d <= within and (best is None or d < best[0]):
            best = (d, item.id)
    return None if best is None else best[1]


def approach_spots(person: Point) -> list[Point]:
    """Return the 16 spots around a person where the robot may stop to hand over."""
    px, py = person
    return [
        (px + PERSON_APPROACH * math.cos(a), py + PERSON_APPROACH * math.sin(a))
        for a in (k * math.pi / 8 for k in range(16))
    ]


def _person_fits(world: WorldSpec, room: Rect, spot: Point, taken: list[Point]) -> bool:
    r = PERSON_RADIUS + 0.05
    body: Rect = ((spot[0] - r, spot[0] + r), (spot[1] - r, spot[1] + r))
    if not geometry.inside(body, room):
        return False
    if any(geometry.overlaps(body, f.footprint) for f in world.furniture):
        return False
    return all(math.dist(spot, other) > 2 * PERSON_RADIUS + 0.1 for other in taken)


def _room(world: WorldSpec, room_id: str) -> RoomSpec:
    room = world.room(room_id)
    if room is None:
        raise SimError(f"no room {room_id!r} in world {world.name!r}")
    return room


def _rect(room: RoomSpec) -> Rect:
    return (room.x, room.y)
