"""World files: load and validate a YAML world into a WorldSpec.

The format is described in the header comment of kb/worlds/default_house.yaml. Every
problem is reported as a WorldError naming the file and the line; nothing is half
loaded. Geometry is checked too, so a world the simulator could not build (overlapping
furniture, a door in no shared wall) never gets that far.
"""

from __future__ import annotations

from pathlib import Path

from yaml.nodes import MappingNode

from kb import geometry
from kb.population import PopulationReader, read_assumptions
from kb.safeload import read_document
from kb.types import TypeHierarchy
from kb.worldspec import (
    NO_SHAPE,
    AssumptionSpec,
    DoorSpec,
    FurnitureSpec,
    ObjectSpec,
    PersonSpec,
    Population,
    RobotSpec,
    RoomSpec,
    WorldError,
    WorldSpec,
)
from kb.yamlnodes import Mapping_, Reader

__all__ = [
    "AssumptionSpec",
    "DoorSpec",
    "FurnitureSpec",
    "ObjectSpec",
    "PersonSpec",
    "Population",
    "RobotSpec",
    "RoomSpec",
    "WorldError",
    "WorldSpec",
    "default_world_path",
    "load_world",
    "parse_world",
]

_TOP_KEYS = frozenset({"name", "speaker", "seed", "kinds", "house", "truth", "knowledge"})
_HOUSE_KEYS = frozenset({"rooms", "doors", "furniture"})
_ROOM_KEYS = frozenset({"id", "x", "y"})
_DOOR_KEYS = frozenset({"id", "rooms", "at", "open"})
_FURNITURE_KEYS = frozenset({"id", "type", "room", "at", "size", "placement"})
# a world for planning alone: what there is and what joins what, no shapes
_SHAPELESS_DOOR_KEYS = frozenset({"id", "rooms", "open"})
_SHAPELESS_FURNITURE_KEYS = frozenset({"id", "type", "room", "placement"})
_TRUTH_KEYS = frozenset({"robot", "people", "objects"})
_KNOWLEDGE_KEYS = _TRUTH_KEYS | {"assumptions"}


WORLDS = Path(__file__).resolve().parent / "worlds"
"""The shipped world files, beside this module. Not found by the package name: run from a
folder that holds a `kb/` folder (`python -m chatbot` puts it first on sys.path), the
name `kb` is that folder, a namespace package, and resources.files("kb") looks there."""


def default_world_path() -> Path:
    """Return the path of the shipped default house."""
    return WORLDS / "default_house.yaml"


def load_world(path: str | Path | None = None, types: TypeHierarchy | None = None) -> WorldSpec:
    """Return the world in the YAML file at ``path`` (None: the default house).

    Raises WorldError, naming the file and line, if it cannot be read or is invalid.
    """
    file = default_world_path() if path is None else Path(path)
    text = read_document(file)
    return parse_world(text, source=str(file), path=file, types=types)


def parse_world(
    text: str,
    source: str = "<world>",
    path: Path | None = None,
    types: TypeHierarchy | None = None,
) -> WorldSpec:
    """Return the world written in ``text``; ``source`` names it in error messages."""
    reader = Reader(source)
    root_node = reader.compose(text)
    if root_node is None:
        raise WorldError("the world file is empty", source=source)
    root = reader.mapping(root_node, "the world file", _TOP_KEYS)
    kinds = _read_kinds(root, types or TypeHierarchy())
    hierarchy = (types or TypeHierarchy()).with_kinds(kinds)
    default_name = path.stem if path is not None else "world"
    name = root.optional_text("name") or default_name
    seed = root.integer("seed", 0)

    house = root.section("house", _HOUSE_KEYS)
    shaped = _has_geometry(house)
    rooms = _read_rooms(house) if shaped else _read_shapeless_rooms(house)
    doors = _read_doors(house, rooms, shaped)
    furniture = _read_furniture(house, rooms, doors, hierarchy, shaped)
    door_ids = {d.id for d in doors}
    house_ids = {r.id for r in rooms} | door_ids | {f.id for f in furniture}

    knowledge_map = root.optional_section("knowledge", _KNOWLEDGE_KEYS)
    truth_map = root.section("truth", _TRUTH_KEYS) if shaped else None
    if not shaped and root.node_of("truth") is not None:
        raise root.error(_SHAPELESS + ": leave 'truth' out, the knowledge is all", "truth")
    if truth_map is None:
        # planning alone: what the robot knows is all there is to go by
        if knowledge_map is None:
            raise root.error(_SHAPELESS + " needs 'knowledge'")
        truth_map = knowledge_map
    truth = PopulationReader(truth_map, "truth", rooms, furniture, hierarchy, door_ids).read(None)
    if knowledge_map is None:
        # The robot always knows where it is; of the rest, nothing.
        knowledge = Population(robot=truth.robot)
        assumptions: tuple[AssumptionSpec, ...] = ()
    else:
        parts = PopulationReader(knowledge_map, "knowledge", rooms, furniture, hierarchy, door_ids)
        knowledge = parts.read(truth.robot)
        known = house_ids | parts.ids | set(knowledge.robot.grippers)
        assumptions = read_assumptions(knowledge_map, known)
        _check_same_things(parts.entries, truth, knowledge)

    speaker = root.ident("speaker")
    for part_name, part in (("truth", truth), ("knowledge", knowledge)):
        if part.person(speaker) is None:
            raise root.error(f"the speaker {speaker!r} is not a person in {part_name}", "speaker")
    return WorldSpec(
        name=name,
        speaker=speaker,
        seed=seed,
        rooms=rooms,
        doors=doors,
        furniture=furniture,
        truth=truth,
        knowledge=knowledge,
        assumptions=assumptions,
        path=path,
        kinds=tuple(kinds.items()),
        geometry=shaped,
    )


def _read_kinds(root: Mapping_, types: TypeHierarchy) -> dict[str, str]:
    """Return the world's own kinds of things ({kind: parent}, e.g. pen: object), each
    under a known type or a kind declared above it."""
    node = root.node_of("kinds")
    if node is None:
        return {}
    if not isinstance(node, MappingNode):
        raise root.reader.error(node, "kinds must map each kind to its parent (pen: object)")
    kinds: dict[str, str] = {}
    for key_node, value_node in node.value:
        kind = root.reader.ident(key_node, "a kind in 'kinds'")
        parent = root.reader.ident(value_node, f"the parent of {kind!r} in 'kinds'")
        if kind in types or kind in kinds:
            raise root.reader.error(key_node, f"the kind {kind!r} is known already")
        if parent not in types and parent not in kinds:
            raise root.reader.error(value_node, f"{parent!r} is not a known type or kind")
        if (types.top(parent) if parent in types else "object") != "object":
            raise root.reader.error(value_node, f"{kind!r} must be a kind of object")
        kinds[kind] = parent
    return kinds


_SHAPELESS = "a world for planning alone (rooms without x and y)"


def _has_geometry(house: Mapping_) -> bool:
    """Return True if the rooms have rectangles: a house for the simulator, else one for
    planning alone (rooms, doors and furniture named, not placed). All or none."""
    nodes = list(house.items("rooms"))
    shaped = [
        isinstance(n, MappingNode) and any(k.value in ("x", "y") for k, _ in n.value)
        for n in nodes
    ]
    if any(shaped) and not all(shaped):
        bad = nodes[shaped.index(False)]
        raise house.reader.error(bad, "give every room x and y, or none (planning alone)")
    return all(shaped) if nodes else True


def _read_shapeless_rooms(house: Mapping_) -> tuple[RoomSpec, ...]:
    rooms: list[RoomSpec] = []
    for node in house.items("rooms"):
        entry = house.reader.mapping(node, "a room", frozenset({"id"}))
        room = RoomSpec(id=entry.ident("id"), x=NO_SHAPE, y=NO_SHAPE)
        if any(other.id == room.id for other in rooms):
            raise entry.error(f"duplicate id {room.id!r}", "id")
        rooms.append(room)
    if not rooms:
        raise house.error("the house needs at least one room", "rooms")
    return tuple(rooms)


def _read_rooms(house: Mapping_) -> tuple[RoomSpec, ...]:
    reader = house.reader
    rooms: list[RoomSpec] = []
    for node in house.items("rooms"):
        entry = reader.mapping(node, "a room", _ROOM_KEYS)
        room = RoomSpec(id=entry.ident("id"), x=entry.pair("x"), y=entry.pair("y"))
        entry.what = f"room {room.id!r}"
        for axis, (low, high) in (("x", room.x), ("y", room.y)):
            if not low < high:
                raise entry.error(f"{entry.what}: {axis} must be [low, high] with low < high", axis)
        for other in rooms:
            if other.id == room.id:
                raise entry.error(f"duplicate id {room.id!r}", "id")
            if geometry.overlaps((room.x, room.y), (other.x, other.y)):
                raise entry.error(f"{entry.what} overlaps room {other.id!r}")
        rooms.append(room)
    if not rooms:
        raise house.error("the house needs at least one room", "rooms")
    return tuple(rooms)


def _read_doors(
    house: Mapping_, rooms: tuple[RoomSpec, ...], shaped: bool = True
) -> tuple[DoorSpec, ...]:
    reader = house.reader
    by_id = {r.id: r for r in rooms}
    doors: list[DoorSpec] = []
    for node in house.items("doors"):
        entry = reader.mapping(node, "a door", _DOOR_KEYS if shaped else _SHAPELESS_DOOR_KEYS)
        door_id = entry.ident("id")
        entry.what = f"door {door_id!r}"
        if door_id in by_id or any(d.id == door_id for d in doors):
            raise entry.error(f"duplicate id {door_id!r}", "id")
        pair = reader.sequence(entry.require("rooms"), f"rooms of {entry.what}")
        if len(pair) != 2:
            raise entry.error(f"{entry.what} must join exactly two rooms", "rooms")
        first, second = (reader.ident(n, f"a room of {entry.what}") for n in pair)
        for room_id in (first, second):
            if room_id not in by_id:
                raise entry.error(f"{entry.what} opens into an unknown room {room_id!r}", "rooms")
        if first == second:
            raise entry.error(f"{entry.what} joins {first!r} to itself", "rooms")
        if not shaped:
            doors.append(DoorSpec(door_id, (first, second), NO_SHAPE, entry.boolean("open", True)))
            continue
        a, b = by_id[first], by_id[second]
        wall = geometry.shared_wall((a.x, a.y), (b.x, b.y))
        if wall is None:
            raise entry.error(f"{entry.what}: rooms {first!r} and {second!r} share no wall")
        at = entry.pair("at")
        if not geometry.on_segment(at, wall):
            raise entry.error(
                f"{entry.what} at {list(at)} is not on the wall between {first!r} and "
                f"{second!r} (from {list(wall[0])} to {list(wall[1])})",
                "at",
            )
        doors.append(DoorSpec(door_id, (first, second), at, entry.boolean("open", True)))
    return tuple(doors)


def _read_furniture(
    house: Mapping_,
    rooms: tuple[RoomSpec, ...],
    doors: tuple[DoorSpec, ...],
    types: TypeHierarchy,
    shaped: bool = True,
) -> tuple[FurnitureSpec, ...]:
    reader = house.reader
    by_id = {r.id: r for r in rooms}
    taken = set(by_id) | {d.id for d in doors}
    furniture: list[FurnitureSpec] = []
    for node in house.items("furniture"):
        keys = _FURNITURE_KEYS if shaped else _SHAPELESS_FURNITURE_KEYS
        entry = reader.mapping(node, "a piece of furniture", keys)
        item_id = entry.ident("id")
        entry.what = f"furniture {item_id!r}"
        if item_id in taken:
            raise entry.error(f"duplicate id {item_id!r}", "id")
        kind = entry.ident("type")
        if kind not in types or not types.is_a(kind, "furniture"):
            raise entry.error(f"{entry.what}: {kind!r} is not a known furniture type", "type")
        room_id = entry.ident("room")
        if room_id not in by_id:
            raise entry.error(f"{entry.what} is in an unknown room {room_id!r}", "room")
        if not shaped:
            taken.add(item_id)
            placement = entry.boolean("placement", True)
            furniture.append(
                FurnitureSpec(item_id, kind, room_id, NO_SHAPE, (0.0, 0.0, 0.0), placement)
            )
            continue
        size = entry.triple("size")
        if min(size) <= 0:
            raise entry.error(f"{entry.what}: every size must be above 0", "size")
        item = FurnitureSpec(
            item_id, kind, room_id, entry.pair("at"), size, entry.boolean("placement", True)
        )
        room = by_id[room_id]
        if not geometry.inside(item.footprint, (room.x, room.y)):
            raise entry.error(f"{entry.what} does not fit inside room {room_id!r}", "at")
        for other in furniture:
            if geometry.overlaps(item.footprint, other.footprint):
                raise entry.error(f"{entry.what} overlaps furniture {other.id!r}", "at")
        taken.add(item_id)
        furniture.append(item)
    return tuple(furniture)


def _check_same_things(
    entries: dict[str, Mapping_], truth: Population, knowledge: Population
) -> None:
    """Refuse a known thing whose id names something of another kind in the truth."""
    for known_object in knowledge.objects:
        entry = entries[known_object.id]
        real = truth.object(known_object.id)
        if truth.person(known_object.id) is not None:
            raise entry.error(f"{known_object.id!r} is a person in truth, not an object", "id")
        if real is not None and real.type != known_object.type:
            raise entry.error(
                f"object {known_object.id!r} is a {real.type} in truth but a "
                f"{known_object.type} in knowledge",
                "type",
            )
    for person in knowledge.people:
        if truth.object(person.id) is not None:
            raise entries[person.id].error(
                f"{person.id!r} is an object in truth, not a person", "id"
            )
