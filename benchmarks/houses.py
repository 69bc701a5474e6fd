"""Generated houses of growing size for the planning benchmarks, as KnowledgeSnapshots.

Rooms sit on a grid joined by doors to their neighbours; each room has a table, a
cupboard, a shelf and a sofa. Thousands of objects (books, cups, toys...) fill the
furniture; only the few the deliveries ask for matter. The robot and the speaker
start in room r0; the other people sit on sofas in other rooms.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass
from types import MappingProxyType

from kb.facts import Fact
from kb.frames import Action, Frame
from kb.snapshot import Belief, Entity, KnowledgeSnapshot

FURNITURE = (("table", "table"), ("cupboard", "cupboard"), ("shelf", "shelf"), ("sofa", "sofa"))
FILLER_TYPES = ("book", "cup", "toy", "bowl", "remote", "sponge", "plate", "mug")
PEOPLE = ("jamie", "mary", "james", "alex", "lisa")


@dataclass(frozen=True)
class House:
    snapshot: KnowledgeSnapshot
    rooms: int
    objects: int


def make_house(rooms: int, objects: int, seed: int = 1) -> House:
    """Return a house of ``rooms`` rooms and ``objects`` filler objects (plus cokes)."""
    rng = random.Random(seed)
    entities: dict[str, Entity] = {"robot": Entity("robot", "robot")}
    beliefs: list[Fact] = []
    cols = math.ceil(math.sqrt(rooms))
    furniture: list[str] = []
    for r in range(rooms):
        room = f"r{r}"
        entities[room] = Entity(room, "room")
        for name, kind in FURNITURE:
            fid = f"{name}_{r}"
            entities[fid] = Entity(fid, kind)
            beliefs += [Fact.of("inRoom", fid, room), Fact.of("placement", fid)]
            furniture.append(fid)
        for other in (r - 1 if r % cols else None, r - cols if r >= cols else None):
            if other is not None and other >= 0:
                door = f"d{other}_{r}"
                entities[door] = Entity(door, "door")
                beliefs += [Fact.of("door", door, f"r{other}", room), Fact.of("open", door)]
    beliefs += [
        Fact.of("inRoom", "robot", "r0"),
        Fact.of("isNear", "robot", "table_0"),
        Fact.of("empty", "hand"),
    ]
    for i, person in enumerate(PEOPLE):
        entities[person] = Entity(person, "female" if i % 2 else "male", person.title())
        room = 0 if i == 0 else (i * 7) % rooms
        beliefs += [
            Fact.of("inRoom", person, f"r{room}"),
            Fact.of("isNear", person, f"sofa_{room}"),
        ]
    for i in range(objects):
        oid = f"o{i}"
        entities[oid] = Entity(oid, rng.choice(FILLER_TYPES))
        place = rng.choice(furniture)
        beliefs += [
            Fact.of("isPlaced", oid, place),
            Fact.of("inRoom", oid, "r" + place.rsplit("_", 1)[1]),
            Fact.of("graspable", oid),
        ]
    snapshot = KnowledgeSnapshot(
        entities=MappingProxyType(entities),
        beliefs=frozenset(Belief(f, 0.0) for f in beliefs),
        assumptions=frozenset(),
        speaker="jamie",
    )
    return House(snapshot, rooms, objects)


def with_known(house: House, things: list[tuple[str, str, str]]) -> House:
    """Return the house with (id, type, furniture) objects the robot has seen."""
    snapshot = house.snapshot
    entities = dict(snapshot.entities)
    beliefs = set(snapshot.beliefs)
    for thing, kind, place in things:
        entities[thing] = Entity(thing, kind)
        room = "r" + place.rsplit("_", 1)[1]
        for fact in (
            Fact.of("isPlaced", thing, place),
            Fact.of("inRoom", thing, room),
            Fact.of("graspable", thing),
        ):
            beliefs.add(Belief(fact, 0.0))
    new = KnowledgeSnapshot(
        entities=MappingProxyType(entities),
        beliefs=frozenset(beliefs),
        assumptions=snapshot.assumptions,
        speaker=snapshot.speaker,
    )
    return House(new, house.rooms, house.objects)


def deliveries(house: House, count: int, assumed: bool) -> tuple[House, list[Frame]]:
    """Return the house and ``count`` delivery frames ("give Mary a coke", ...).

    Without ``assumed`` each wanted drink is known, two rooms away; with it the robot
    knows none and must assume where they are.
    """
    kinds = ("coke", "beer", "juice", "water")
    frames = []
    known = []
    for i in range(count):
        kind = kinds[i % len(kinds)]
        person = PEOPLE[i % len(PEOPLE)]
        frames.append(Frame(Action.GIVE, object=kind, goal=person))
        if not assumed:
            room = min(house.rooms - 1, 2 + i)
            known.append((f"{kind}_k{i}", kind, f"cupboard_{room}"))
    if known:
        house = with_known(house, known)
    return house, frames
