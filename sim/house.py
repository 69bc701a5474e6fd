"""The house in pybullet: floors, walls, doors, furniture, objects and people as bodies.

Built from the truth part of a WorldSpec (the knowledge part is never read). Static
things have mass 0; objects are dynamic and rest on their furniture under gravity;
people are static bodies the scripts may move. The house keeps the map from body ids
back to world ids, which perception needs to name what the camera sees.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import pybullet as pb

from kb.worldspec import DoorSpec, FurnitureSpec, ObjectSpec, PersonSpec, WorldSpec
from sim import bodies, layout, shapes
from sim.navgrid import NavGrid
from sim.scene import BoxGeom, HouseScene, ThingPose
from sim.shapes import Shape, ShapeKind

Point = tuple[float, float]

PERSON_HEIGHT = 1.7
HAND_HEIGHT = 1.0
DOOR_THICKNESS = 0.04


@dataclass
class Thing:
    """An object or person in the sim (mutable: the world changes)."""

    id: str
    kind: str
    body: int
    label: str
    type: str
    half_size: tuple[float, float, float]
    colour: shapes.Rgba
    spec: ObjectSpec | PersonSpec
    held_by: str | None = None
    constraint: int | None = None
    holder_body: int | None = None


class House:
    """Owns the house's bodies in one physics connection (passed in, never global)."""

    def __init__(self, client: Any, world: WorldSpec) -> None:
        layout.check_world(world)
        self.client = client
        self.world = world
        self.boxes: list[BoxGeom] = []
        self.furniture_body: dict[str, int] = {}
        self.door_body: dict[str, int] = {}
        self.door_open: dict[str, bool] = {d.id: d.open for d in world.doors}
        self.blocks: dict[str, int] = {}
        self.things: dict[str, Thing] = {}
        self.body_of: dict[int, str] = {}
        self._nav: NavGrid | None = None
        self._build_static()
        for door in world.doors:
            self.door_body[door.id] = bodies.box(
                self.client, self._door_pose(door)[0], self._door_half(door), shapes.DOOR_COLOUR
            )
        self._place_people(world.truth.people)
        self._place_objects([o for o in world.truth.objects if o.held_by is None])
        for obj in world.truth.objects:
            if obj.held_by is not None and obj.held_by != world.truth.robot.id:
                self._give_to(obj, obj.held_by)

    # -- building -------------------------------------------------------------------

    def _build_static(self) -> None:
        for room in self.world.rooms:
            (x0, x1), (y0, y1) = room.x, room.y
            centre, half = (
                ((x0 + x1) / 2, (y0 + y1) / 2, -0.05),
                ((x1 - x0) / 2, (y1 - y0) / 2, 0.05),
            )
            bodies.box(self.client, centre, half, shapes.FLOOR_COLOUR)
            self.boxes.append(BoxGeom(room.id, "floor", centre, half, shapes.FLOOR_COLOUR, room.id))
        for i, wall in enumerate(layout.walls_of(self.world)):
            centre = (wall.centre[0], wall.centre[1], layout.WALL_HEIGHT / 2)
            half = (wall.half[0], wall.half[1], layout.WALL_HEIGHT / 2)
            bodies.box(self.client, centre, half, shapes.WALL_COLOUR)
            self.boxes.append(BoxGeom(f"wall{i}", "wall", centre, half, shapes.WALL_COLOUR))
        for item in self.world.furniture:
            self._add_furniture(item)

    def _add_furniture(self, item: FurnitureSpec) -> None:
        colour = shapes.FURNITURE_COLOURS.get(item.type, shapes.DEFAULT_FURNITURE_COLOUR)
        centre = (item.at[0], item.at[1], item.size[2] / 2)
        half = (item.size[0] / 2, item.size[1] / 2, item.size[2] / 2)
        body = bodies.box(self.client, centre, half, colour)
        self.furniture_body[item.id] = body
        self.body_of[body] = item.id
        self.boxes.append(BoxGeom(item.id, "furniture", centre, half, colour, item.id))

    def _door_half(self, door: DoorSpec) -> tuple[float, float, float]:
        axis = layout.door_axis(self.world, door)
        t, w = DOOR_THICKNESS / 2, layout.DOOR_WIDTH / 2
        return (t, w, 1.0) if axis == 0 else (w, t, 1.0)

    def _door_pose(self, door: DoorSpec) -> tuple[tuple[float, float, float], float]:
        """Return the panel's centre and yaw: in the gap when closed, swung aside when open."""
        axis = layout.door_axis(self.world, door)
        x, y = door.at
        if not self.door_open[door.id]:
            return (x, y, 1.0), 0.0
        w = layout.DOOR_WIDTH / 2
        # Swung 90 degrees into the first room, hinged at the gap's low end.
        first = self.world.room(door.rooms[0])
        assert first is not None
        if axis == 0:
            into = -1.0 if first.x[0] < x else 1.0
            return (x + into * w, y - w, 1.0), math.pi / 2
        into = -1.0 if first.y[0] < y else 1.0
        return (x - w, y + into * w, 1.0), math.pi / 2

    def _place_people(self, people: tuple[PersonSpec, ...]) -> None:
        for person in people:
            self.add_person(person)

    def _place_objects(self, objects: list[ObjectSpec]) -> None:
        for obj, item, spot in layout.object_places(self.world, objects):
            self._spawn_object(obj, item, spot)

    def _placement(self, place: str, object_id: str) -> FurnitureSpec:
        return layout.placement(self.world, place, object_id)

    def _spawn_object(self, obj: ObjectSpec, item: FurnitureSpec, spot: layout.Point) -> None:
        shape = shapes.object_shape(obj.type, obj.size)
        colour = shapes.colour_rgba(obj.colour)
        z = item.size[2] + shape.half_extents[2] + 0.001
        body = bodies.primitive(self.client, shape, colour, (spot[0], spot[1], z))
        self.things[obj.id] = Thing(
            obj.id, "object", body, obj.perception_label, obj.type, shape.half_extents, colour, obj
        )
        self.body_of[body] = obj.id

    def _give_to(self, obj: ObjectSpec, person: str) -> None:
        """Put an object in a person's hand (a world may start that way)."""
        holder = self.things.get(person)
        if holder is None or holder.kind != "person":
            raise layout.SimError(f"{obj.id} is held by {person!r}, who is not in the house")
        shape = shapes.object_shape(obj.type, obj.size)
        colour = shapes.colour_rgba(obj.colour)
        x, y, _ = self.position(person)
        # People face into their room, so what they hold is on that side of them.
        room = self.world.room(self.world.room_at((x, y)) or "")
        cx, cy = room.centre if room is not None else (x + 1.0, y)
        heading = math.atan2(cy - y, cx - x)
        reach = layout.PERSON_RADIUS + shape.radius + 0.01
        hand = (x + reach * math.cos(heading), y + reach * math.sin(heading), HAND_HEIGHT)
        body = bodies.primitive(self.client, shape, colour, hand)
        self.things[obj.id] = Thing(
            obj.id, "object", body, obj.perception_label, obj.type, shape.half_extents, colour, obj
        )
        self.body_of[body] = obj.id
        self.hold(obj.id, person, holder.body, -1)

    # -- changes (robot actions and scripted events) -----------------------------------

    def add_person(self, person: PersonSpec) -> None:
        if person.near is None:
            raise layout.SimError(f"{person.id} has no place to stand (no `near`)")
        taken = [self.position(t.id)[:2] for t in self.things.values() if t.kind == "person"]
        x, y = layout.person_spot(self.world, person.near, taken, self._servable(taken))
        r = layout.PERSON_RADIUS
        standing = Shape(ShapeKind.CYLINDER, (r, r, PERSON_HEIGHT / 2), mass=0.0)
        body = bodies.primitive(
            self.client, standing, shapes.PERSON_COLOUR, (x, y, PERSON_HEIGHT / 2)
        )
        self.things[person.id] = Thing(
            person.id,
            "person",
            body,
            person.id,
            "human",
            (r, r, PERSON_HEIGHT / 2),
            shapes.PERSON_COLOUR,
            person,
        )
        self.body_of[body] = person.id

    def add_object(self, obj: ObjectSpec) -> None:
        assert obj.on is not None
        item = self._placement(obj.on, obj.id)
        self._spawn_object(obj, item, self._free_spot_on(item, obj, obj.id))

    def _free_spot_on(self, item: FurnitureSpec, obj: ObjectSpec, salt: str) -> layout.Point:
        occupied = [
            (self.position(t.id)[:2], max(t.half_size[:2]))
            for t in self.things.values()
            if t.kind == "object" and self.resting_on(t.id) == item.id
        ]
        radius = shapes.object_shape(obj.type, obj.size).radius
        return layout.free_spot(self.world, item, radius, occupied, salt)

    def remove(self, thing_id: str) -> None:
        thing = self.things.pop(thing_id)
        if thing.constraint is not None:
            self.client.removeConstraint(thing.constraint)
        self.client.removeBody(thing.body)
        del self.body_of[thing.body]

    def move_object(self, object_id: str, to: str, salt: str) -> None:
        thing = self.things[object_id]
        assert isinstance(thing.spec, ObjectSpec)
        item = self._placement(to, object_id)
        self.release(object_id)
        x, y = self._free_spot_on(item, thing.spec, salt)
        z = item.size[2] + thing.half_size[2] + 0.001
        self.client.resetBasePositionAndOrientation(thing.body, (x, y, z), (0, 0, 0, 1))
        self.client.resetBaseVelocity(thing.body, (0, 0, 0), (0, 0, 0))

    def _servable(self, taken: list[Point]) -> Callable[[Point], bool]:
        """Return whether the robot could get next to a person standing at a spot: a
        free spot beside them with a way to it from the middle of their room (free
        floor alone is not enough: between a bed, a nightstand and a wall it is boxed in)."""
        if self._nav is None:
            self._nav = NavGrid(self.world)
        others = self._nav.with_obstacles((), taken)

        def servable(spot: Point) -> bool:
            room = self.world.room_at(spot)
            spec = None if room is None else self.world.room(room)
            if room is None or spec is None:
                return False
            grid = others.with_obstacles((), [spot])
            start = grid.nearest_free(spec.centre, (room,), within=3.0)
            return start is not None and any(
                grid.free(beside, (room,)) and grid.path(start, beside, (room,)) is not None
                for beside in layout.approach_spots(spot)
            )

        return servable

    def move_person(self, person_id: str, near: str) -> None:
        thing = self.things.pop(person_id)
        taken = [self.position(t.id)[:2] for t in self.things.values() if t.kind == "person"]
        self.things[person_id] = thing
        x, y = layout.person_spot(self.world, near, taken, self._servable(taken))
        self.client.resetBasePositionAndOrientation(
            thing.body, (x, y, PERSON_HEIGHT / 2), (0, 0, 0, 1)
        )
        assert isinstance(thing.spec, PersonSpec)
        room = self.world.room_of(near)
        thing.spec = PersonSpec(thing.id, thing.spec.name, thing.spec.gender, room, near)

    def open_door(self, door_id: str) -> None:
        door = self.world.door(door_id)
        assert door is not None
        self.door_open[door_id] = True
        centre, yaw = self._door_pose(door)
        quat = self.client.getQuaternionFromEuler((0, 0, yaw))
        self.client.resetBasePositionAndOrientation(self.door_body[door_id], centre, quat)

    def block(self, door_id: str) -> None:
        """Put a crate in the doorway: the robot finds out when it drives into it."""
        door = self.world.door(door_id)
        assert door is not None
        half = (0.25, 0.25, 0.3)
        body = bodies.box(self.client, (door.at[0], door.at[1], 0.3), half, shapes.BLOCK_COLOUR)
        self.blocks[door_id] = body
        self.body_of[body] = f"block_{door_id}"

    def hold(self, thing_id: str, holder: str, holder_body: int, link: int) -> None:
        """Fix an object to a holder's link (the robot's tool, a person's hand)."""
        c = self.client
        thing = self.things[thing_id]
        self.release(thing_id)
        hp, hq = self._link_pose(holder_body, link)
        op, oq = c.getBasePositionAndOrientation(thing.body)
        inv_p, inv_q = c.invertTransform(hp, hq)
        rel_p, rel_q = c.multiplyTransforms(inv_p, inv_q, op, oq)
        thing.constraint = c.createConstraint(
            holder_body,
            link,
            thing.body,
            -1,
            pb.JOINT_FIXED,
            (0, 0, 0),
            rel_p,
            (0, 0, 0),
            rel_q,
            (0, 0, 0, 1),
        )
        c.changeConstraint(thing.constraint, maxForce=2000)
        self._collide(thing.body, holder_body, enable=False)  # it moves with its holder
        thing.held_by = holder
        thing.holder_body = holder_body

    def release(self, thing_id: str) -> None:
        thing = self.things[thing_id]
        if thing.constraint is not None:
            self.client.removeConstraint(thing.constraint)
        if thing.holder_body is not None:
            self._collide(thing.body, thing.holder_body, enable=True)
        thing.constraint = None
        thing.held_by = None
        thing.holder_body = None

    def _collide(self, body: int, other: int, *, enable: bool) -> None:
        for link in range(-1, self.client.getNumJoints(other)):
            self.client.setCollisionFilterPair(body, other, -1, link, int(enable))

    def _link_pose(self, body: int, link: int) -> tuple[Any, Any]:
        if link < 0:
            pos, quat = self.client.getBasePositionAndOrientation(body)
            return pos, quat
        state = self.client.getLinkState(body, link, computeForwardKinematics=True)
        return state[4], state[5]

    # -- reading ----------------------------------------------------------------------

    def position(self, thing_id: str) -> tuple[float, float, float]:
        pos, _ = self.client.getBasePositionAndOrientation(self.things[thing_id].body)
        return (float(pos[0]), float(pos[1]), float(pos[2]))

    def resting_on(self, thing_id: str) -> str | None:
        """Return the furniture an object stands on (by where it is), or None."""
        thing = self.things[thing_id]
        if thing.held_by is not None or thing.kind != "object":
            return None
        x, y, z = self.position(thing_id)
        # Fallen over is still on it: allow for the longest half extent, not just height.
        reach = max(thing.half_size) + 0.04
        for item in self.world.furniture:
            (x0, x1), (y0, y1) = item.footprint
            if x0 <= x <= x1 and y0 <= y <= y1 and 0.0 <= z - item.size[2] <= reach:
                return item.id
        return None

    def on(self, place: str) -> list[str]:
        """Return the ids of the objects standing on a piece of furniture, sorted."""
        return sorted(
            t
            for t, th in self.things.items()
            if th.kind == "object" and self.resting_on(t) == place
        )

    def scene(self) -> HouseScene:
        return HouseScene(self.world.name, tuple(self.boxes))

    def poses(self) -> tuple[ThingPose, ...]:
        c = self.client
        out = []
        for thing in sorted(self.things.values(), key=lambda t: t.id):
            pos, quat = c.getBasePositionAndOrientation(thing.body)
            out.append(
                ThingPose(
                    thing.id,
                    thing.kind,
                    thing.label,
                    tuple(pos),
                    tuple(quat),
                    thing.half_size,
                    thing.colour,
                )
            )
        return tuple(out)

    def door_boxes(self) -> tuple[BoxGeom, ...]:
        out = []
        for door in self.world.doors:
            pos, _ = self.client.getBasePositionAndOrientation(self.door_body[door.id])
            half = self._door_half(door)
            if self.door_open[door.id]:
                half = (half[1], half[0], half[2])
            state = "open" if self.door_open[door.id] else "closed"
            out.append(
                BoxGeom(
                    door.id, "door", tuple(pos), half, shapes.DOOR_COLOUR, f"{door.id} ({state})"
                )
            )
        for door_id, body in sorted(self.blocks.items()):
            pos, _ = self.client.getBasePositionAndOrientation(body)
            out.append(
                BoxGeom(
                    f"block_{door_id}",
                    "block",
                    tuple(pos),
                    (0.25, 0.25, 0.3),
                    shapes.BLOCK_COLOUR,
                    "obstacle",
                )
            )
        return tuple(out)
