"""Read the moving part of a world file (robot, people, objects) and its assumptions.

Used by kb/world.py for both ``truth`` and ``knowledge``; the house (rooms, furniture)
is read first and passed in, so every reference can be checked with its line.
"""

from __future__ import annotations

from collections.abc import Iterable

from yaml.nodes import Node

from kb import geometry
from kb.facts import ARITY, Fact, FactError, Pred, check_arg
from kb.snapshot import Source
from kb.types import TypeHierarchy
from kb.worldspec import (
    AssumptionSpec,
    FurnitureSpec,
    ObjectSpec,
    PersonSpec,
    Population,
    RobotSpec,
    RoomSpec,
)
from kb.yamlnodes import Mapping_

_ROBOT_KEYS = frozenset({"id", "room", "near", "grippers"})
_PERSON_KEYS = frozenset({"id", "name", "gender", "room", "near"})
_OBJECT_KEYS = frozenset(
    {"id", "type", "on", "colour", "size", "owner", "label", "held_by", "at", "graspable"}
)
_ASSUMPTION_KEYS = frozenset({"fact", "source"})


class PopulationReader:
    """Reads one population (``truth`` or ``knowledge``) against a known house."""

    def __init__(
        self,
        part: Mapping_,
        part_name: str,
        rooms: Iterable[RoomSpec],
        furniture: Iterable[FurnitureSpec],
        types: TypeHierarchy,
        doors: Iterable[str] = (),
    ) -> None:
        self.part = part
        self.part_name = part_name
        self.rooms = {r.id: r for r in rooms}
        self.furniture = {f.id: f for f in furniture}
        self.types = types
        self.doors = set(doors)
        self.grippers: set[str] = set()
        self.entries: dict[str, Mapping_] = {}
        """The mapping each person and object id was read from (for error lines)."""

    @property
    def ids(self) -> set[str]:
        """Return the ids of the robot, the people and the objects read so far."""
        return set(self.entries)

    def read(self, default_robot: RobotSpec | None) -> Population:
        """Return the population; without a ``robot`` entry, ``default_robot`` (if any)."""
        if default_robot is None:
            robot_map: Mapping_ | None = self.part.section("robot", _ROBOT_KEYS)
        else:
            robot_map = self.part.optional_section("robot", _ROBOT_KEYS)
        robot_entry = robot_map or self.part
        robot = self._robot(robot_map, default_robot) if robot_map else default_robot
        if robot is None:
            raise self.part.error(f"{self.part_name} needs 'robot'")
        self._claim(robot.id, robot_entry)
        self.grippers = set(robot.grippers)
        raw_people = [self._person(node) for node in self.part.items("people")]
        people = tuple(self._place_person(p, raw_people) for p in raw_people)
        for gripper in robot.grippers:
            if (
                gripper
                in self.entries.keys() | self.furniture.keys() | self.rooms.keys() | self.doors
            ):
                raise robot_entry.error(f"gripper {gripper!r} reuses an id", "grippers")
        by_person = {p.id: p for p in people}
        objects = tuple(self._object(node, robot, by_person) for node in self.part.items("objects"))
        held = [o.id for o in objects if o.held_by == robot.id]
        if len(held) > len(robot.grippers):
            raise self.part.error(
                f"the robot holds {held} but has only {len(robot.grippers)} grippers"
            )
        return Population(robot=robot, people=people, objects=objects)

    def _claim(self, entity_id: str, entry: Mapping_) -> None:
        taken = self.entries.keys() | self.furniture.keys() | self.rooms.keys()
        taken |= self.doors | self.grippers
        if entity_id in taken:
            raise entry.error(f"duplicate id {entity_id!r} in {self.part_name}", "id")
        self.entries[entity_id] = entry

    def _robot(self, entry: Mapping_, default: RobotSpec | None) -> RobotSpec:
        entry.what = f"the robot in {self.part_name}"
        robot_id = entry.optional_ident("id") or (default.id if default else "robot")
        if default is not None and robot_id != default.id:
            raise entry.error(f"the robot is {default.id!r} in truth, not {robot_id!r}", "id")
        near = entry.optional_ident("near")
        if near is not None and near not in self.furniture:
            raise entry.error(f"{entry.what} is near an unknown place {near!r}", "near")
        room = self._room_with_near(entry, entry.optional_ident("room"), near)
        if room is None:
            raise entry.error(f"{entry.what} needs a room (or a place it is near)")
        grippers = tuple(
            entry.reader.ident(node, "a gripper of the robot") for node in entry.items("grippers")
        )
        if len(set(grippers)) != len(grippers):
            raise entry.error("the robot's grippers must have different ids", "grippers")
        if entry.node_of("grippers") is not None and not grippers:
            raise entry.error("the robot needs at least one gripper", "grippers")
        return RobotSpec(room=room, near=near, id=robot_id, grippers=grippers or ("hand",))

    def _room_with_near(self, entry: Mapping_, room: str | None, near: str | None) -> str | None:
        """Return the room, checked against the room of the furniture it is near."""
        if room is not None and room not in self.rooms:
            raise entry.error(f"{entry.what} is in an unknown room {room!r}", "room")
        if near is None or near not in self.furniture:
            return room
        near_room = self.furniture[near].room
        if room is not None and room != near_room:
            raise entry.error(f"{entry.what} is near {near!r}, which is in {near_room!r}", "room")
        return near_room

    def _person(self, node: Node) -> tuple[PersonSpec, Mapping_]:
        entry = self.part.reader.mapping(node, f"a person in {self.part_name}", _PERSON_KEYS)
        person_id = entry.ident("id")
        entry.what = f"person {person_id!r}"
        self._claim(person_id, entry)
        gender = entry.optional_ident("gender")
        genders = self.types.children("human")
        if gender is not None and gender not in genders:
            raise entry.error(f"{entry.what}: gender {gender!r} is not one of {genders}", "gender")
        near = entry.optional_ident("near")
        room = self._room_with_near(entry, entry.optional_ident("room"), near)
        name = entry.optional_text("name") or ""
        return PersonSpec(person_id, name, gender, room, near), entry

    def _place_person(
        self, raw: tuple[PersonSpec, Mapping_], everyone: list[tuple[PersonSpec, Mapping_]]
    ) -> PersonSpec:
        """Return the person with ``near`` checked and the room taken from a person near."""
        person, entry = raw
        if person.near is None or person.near in self.furniture:
            return person
        others = {p.id: p for p, _ in everyone}
        other = others.get(person.near)
        if other is None or other.id == person.id:
            raise entry.error(f"{entry.what} is near an unknown place {person.near!r}", "near")
        if person.room is not None and other.room is not None and other.room != person.room:
            raise entry.error(
                f"{entry.what} is near {other.id!r}, who is in {other.room!r}", "room"
            )
        return PersonSpec(
            person.id, person.name, person.gender, person.room or other.room, other.id
        )

    def _object(self, node: Node, robot: RobotSpec, people: dict[str, PersonSpec]) -> ObjectSpec:
        entry = self.part.reader.mapping(node, f"an object in {self.part_name}", _OBJECT_KEYS)
        object_id = entry.ident("id")
        entry.what = f"object {object_id!r}"
        self._claim(object_id, entry)
        kind = entry.ident("type")
        if kind not in self.types or not self.types.is_a(kind, "object"):
            raise entry.error(f"{entry.what}: {kind!r} is not a known object type", "type")
        on, held_by, at = entry.optional_ident("on"), entry.optional_ident("held_by"), None
        if on is not None and held_by is not None:
            raise entry.error(f"{entry.what} cannot be both on {on!r} and held by {held_by!r}")
        if on is not None:
            place = self.furniture.get(on)
            if place is None:
                raise entry.error(f"{entry.what} is on an unknown place {on!r}", "on")
            if not place.placement:
                raise entry.error(f"{entry.what} is on {on!r}, where nothing can be put", "on")
            at = entry.optional_pair("at")
            if at is not None and not geometry.contains(place.footprint, at):
                raise entry.error(f"{entry.what} at {list(at)} is not on {on!r}", "at")
        elif entry.node_of("at") is not None:
            raise entry.error(f"{entry.what}: 'at' is a place on its furniture; add 'on'", "at")
        if held_by is not None and held_by != robot.id and held_by not in people:
            raise entry.error(f"{entry.what} is held by an unknown {held_by!r}", "held_by")
        owner = entry.optional_ident("owner")
        if owner is not None and owner not in people:
            raise entry.error(f"{entry.what} belongs to an unknown person {owner!r}", "owner")
        return ObjectSpec(
            id=object_id,
            type=kind,
            on=on,
            colour=entry.optional_ident("colour"),
            size=entry.optional_ident("size"),
            owner=owner,
            label=entry.optional_ident("label"),
            held_by=held_by,
            at=at,
            graspable=entry.boolean("graspable", True),
        )


def read_assumptions(part: Mapping_, known_ids: set[str]) -> tuple[AssumptionSpec, ...]:
    """Return the ``assumptions`` of a knowledge part; every id must be known."""
    reader = part.reader
    assumptions: list[AssumptionSpec] = []
    for node in part.items("assumptions"):
        entry = reader.mapping(node, "an assumption", _ASSUMPTION_KEYS)
        terms = reader.sequence(entry.require("fact"), "the fact of an assumption")
        if not terms:
            raise entry.error("an assumption's fact must be [predicate, argument, ...]", "fact")
        pred_name = reader.text(terms[0], "a predicate")
        if pred_name not in Pred._value2member_map_:
            known = ", ".join(p.value for p in Pred)
            raise reader.error(terms[0], f"unknown predicate {pred_name!r} (known: {known})")
        pred = Pred(pred_name)
        if len(terms) - 1 != ARITY[pred]:
            raise entry.error(f"{pred.value} takes {ARITY[pred]} arguments", "fact")
        args = tuple(_fact_arg(entry, term, known_ids) for term in terms[1:])
        source_name = reader.text(entry.require("source"), "the source of an assumption")
        if source_name not in Source._value2member_map_:
            known = ", ".join(s.value for s in Source)
            raise entry.error(f"unknown source {source_name!r} (known: {known})", "source")
        assumptions.append(AssumptionSpec(Fact(pred, args), Source(source_name)))
    return tuple(assumptions)


def _fact_arg(entry: Mapping_, term: Node, known_ids: set[str]) -> str | int:
    reader = entry.reader
    if reader.is_int(term):
        value: str | int = reader.integer(term, "a number in a fact")
    else:
        value = reader.ident(term, "an argument of a fact")
        if value not in known_ids:
            raise reader.error(term, f"the fact names an unknown thing {value!r}")
    try:
        return check_arg(value)
    except FactError as error:
        raise reader.error(term, str(error)) from None
