"""The parts of a world file as frozen data: the house, the truth and the knowledge.

kb/world.py reads and validates a YAML file into these; the sim builds ``truth`` and
the KB seeds itself from the house plus ``knowledge``. Every id here has been checked
against ``^[a-z][a-z0-9_]*$`` by the loader, so none of it can smuggle program text.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from kb.facts import Fact
from kb.snapshot import Source


class WorldError(ValueError):
    """A world file that cannot be used; the message names the file and the line."""

    def __init__(self, message: str, *, source: str = "<world>", line: int | None = None):
        self.source = source
        self.line = line
        self.reason = message
        where = source if line is None else f"{source}:{line}"
        super().__init__(f"{where}: {message}")


Point = tuple[float, float]

NO_SHAPE: Point = (0.0, 0.0)
"""The x, y, ``at`` of a world for planning alone (``WorldSpec.geometry`` False): it
says which rooms, doors and furniture there are, not where; nothing that needs a shape
(the simulator, its layout) takes such a world."""


@dataclass(frozen=True)
class RoomSpec:
    """A room: an axis-aligned rectangle, x and y as (low, high) in metres."""

    id: str
    x: Point
    y: Point

    def contains(self, point: Point) -> bool:
        """Return True if the point is inside the room or on its walls."""
        return self.x[0] <= point[0] <= self.x[1] and self.y[0] <= point[1] <= self.y[1]

    @property
    def centre(self) -> Point:
        return ((self.x[0] + self.x[1]) / 2, (self.y[0] + self.y[1]) / 2)


@dataclass(frozen=True)
class DoorSpec:
    """A door in the wall between two rooms, ``at`` a point on that wall."""

    id: str
    rooms: tuple[str, str]
    at: Point
    open: bool


@dataclass(frozen=True)
class FurnitureSpec:
    """A piece of furniture: centre ``at``, size (along x, along y, height) in metres."""

    id: str
    type: str
    room: str
    at: Point
    size: tuple[float, float, float]
    placement: bool = True
    """True if objects can be put on it."""

    @property
    def footprint(self) -> tuple[Point, Point]:
        """Return the ((x low, x high), (y low, y high)) rectangle it covers."""
        half_x, half_y = self.size[0] / 2, self.size[1] / 2
        return (
            (self.at[0] - half_x, self.at[0] + half_x),
            (self.at[1] - half_y, self.at[1] + half_y),
        )


@dataclass(frozen=True)
class PersonSpec:
    """A person; room and near are None where the robot does not know them."""

    id: str
    name: str
    gender: str | None
    room: str | None
    near: str | None


@dataclass(frozen=True)
class ObjectSpec:
    """A movable object; ``on`` and ``held_by`` are None where its place is unknown."""

    id: str
    type: str
    on: str | None
    colour: str | None
    size: str | None
    owner: str | None
    label: str | None
    held_by: str | None = None
    at: Point | None = None
    """Where on its furniture (x, y); None lets the sim choose."""
    graspable: bool = True
    """False for things the robot must not pick up (a heavy vase)."""

    @property
    def perception_label(self) -> str:
        """Return the name perception gives it: its label, or its type if it has none."""
        return self.label or self.type


@dataclass(frozen=True)
class RobotSpec:
    room: str
    near: str | None
    id: str = "robot"
    grippers: tuple[str, ...] = ("hand",)
    """Plain gripper ids (empty(G), inHand(O, G)), not entities."""


@dataclass(frozen=True)
class AssumptionSpec:
    fact: Fact
    source: Source


@dataclass(frozen=True)
class Population:
    """What moves in the house: the robot, the people and the objects."""

    robot: RobotSpec
    people: tuple[PersonSpec, ...] = ()
    objects: tuple[ObjectSpec, ...] = ()

    def person(self, person_id: str) -> PersonSpec | None:
        return next((p for p in self.people if p.id == person_id), None)

    def object(self, object_id: str) -> ObjectSpec | None:
        return next((o for o in self.objects if o.id == object_id), None)


@dataclass(frozen=True)
class WorldSpec:
    """A whole world file: the house, the truth, and what the robot knows at the start."""

    name: str
    speaker: str
    seed: int
    rooms: tuple[RoomSpec, ...]
    doors: tuple[DoorSpec, ...]
    furniture: tuple[FurnitureSpec, ...]
    truth: Population
    knowledge: Population
    assumptions: tuple[AssumptionSpec, ...] = ()
    path: Path | None = None
    kinds: tuple[tuple[str, str], ...] = ()
    geometry: bool = True
    """False for a world for planning alone: rooms, doors and furniture with no shape
    (NO_SHAPE), no truth of its own (what the robot knows stands for it)."""
    """The world's own kinds of things (kind, parent), beside the built-in ones (pairs,
    not a mapping: a world goes to the simulator's process by pickle)."""

    def room(self, room_id: str) -> RoomSpec | None:
        return next((r for r in self.rooms if r.id == room_id), None)

    def door(self, door_id: str) -> DoorSpec | None:
        return next((d for d in self.doors if d.id == door_id), None)

    def furniture_by_id(self, furniture_id: str) -> FurnitureSpec | None:
        return next((f for f in self.furniture if f.id == furniture_id), None)

    def furniture_in(self, room_id: str) -> tuple[FurnitureSpec, ...]:
        """Return the furniture of one room, in file order."""
        return tuple(f for f in self.furniture if f.room == room_id)

    def rooms_of_door(self, door_id: str) -> tuple[str, str] | None:
        door = self.door(door_id)
        return None if door is None else door.rooms

    def doors_of(self, room_id: str) -> tuple[DoorSpec, ...]:
        """Return the doors into or out of one room."""
        return tuple(d for d in self.doors if room_id in d.rooms)

    def room_of(self, place_id: str) -> str | None:
        """Return the room a room, furniture or door (its first room) id is in, else None."""
        if self.room(place_id) is not None:
            return place_id
        furniture = self.furniture_by_id(place_id)
        if furniture is not None:
            return furniture.room
        door = self.door(place_id)
        return None if door is None else door.rooms[0]

    def room_at(self, point: Point) -> str | None:
        """Return the first room (file order) containing the point, or None."""
        return next((r.id for r in self.rooms if r.contains(point)), None)

    @property
    def house_ids(self) -> frozenset[str]:
        """Return the ids of rooms, doors and furniture."""
        return frozenset(
            [r.id for r in self.rooms] + [d.id for d in self.doors] + [f.id for f in self.furniture]
        )
