"""What the robot knows at the start of a world: its entities and facts, from the file.

The house (rooms, doors, furniture) is known in full; of the people and objects, only
the ``knowledge`` part. Pure functions: the store writes what these return.
"""

from __future__ import annotations

from dataclasses import dataclass

from kb.facts import Fact, Pred
from kb.snapshot import Entity
from kb.worldspec import AssumptionSpec, ObjectSpec, PersonSpec, RobotSpec, WorldSpec


@dataclass(frozen=True)
class Seed:
    """The initial knowledge: entities in file order, beliefs (time 0) and assumptions."""

    entities: tuple[Entity, ...]
    beliefs: tuple[Fact, ...]
    assumptions: tuple[AssumptionSpec, ...]
    speaker: str
    robot: str
    grippers: tuple[str, ...]


def seed_of(world: WorldSpec) -> Seed:
    """Return the initial knowledge of ``world``."""
    known = world.knowledge
    entities = (
        [Entity(r.id, "room") for r in world.rooms]
        + [Entity(d.id, "door") for d in world.doors]
        + [Entity(f.id, f.type) for f in world.furniture]
        + [Entity(known.robot.id, "robot")]
        + [Entity(p.id, p.gender or "human", p.name) for p in known.people]
        # a label is what perception calls the thing: its name, as when it is seen
        + [Entity(o.id, o.type, (o.label or "").replace("_", " ")) for o in known.objects]
    )
    facts: list[Fact] = []
    for door in world.doors:
        facts.append(Fact(Pred.DOOR, (door.id, *door.rooms)))
        if door.open:
            facts.append(Fact(Pred.OPEN, (door.id,)))
    for item in world.furniture:
        facts.append(Fact(Pred.IN_ROOM, (item.id, item.room)))
        if item.placement:
            facts.append(Fact(Pred.PLACEMENT, (item.id,)))
    held = [o.id for o in known.objects if o.held_by == known.robot.id]
    facts.extend(_robot_facts(known.robot, held))
    for person in known.people:
        facts.extend(_person_facts(person))
    for thing in known.objects:
        facts.extend(_object_facts(thing, world, known.robot))
    return Seed(
        entities=tuple(entities),
        beliefs=tuple(facts),
        assumptions=world.assumptions,
        speaker=world.speaker,
        robot=known.robot.id,
        grippers=known.robot.grippers,
    )


def _robot_facts(robot: RobotSpec, held: list[str]) -> list[Fact]:
    """Return where the robot is, what its grippers hold (in order) and which are empty."""
    facts = [Fact(Pred.IN_ROOM, (robot.id, robot.room))]
    if robot.near is not None:
        facts.append(Fact(Pred.IS_NEAR, (robot.id, robot.near)))
    for index, gripper in enumerate(robot.grippers):
        if index < len(held):
            facts.append(Fact(Pred.IS_HELD, (held[index], robot.id)))
            facts.append(Fact(Pred.IN_HAND, (held[index], gripper)))
        else:
            facts.append(Fact(Pred.EMPTY, (gripper,)))
    return facts


def _person_facts(person: PersonSpec) -> list[Fact]:
    facts: list[Fact] = []
    if person.room is not None:
        facts.append(Fact(Pred.IN_ROOM, (person.id, person.room)))
    if person.near is not None:
        facts.append(Fact(Pred.IS_NEAR, (person.id, person.near)))
    if person.gender is not None:
        facts.append(Fact(Pred.GENDER, (person.id, person.gender)))
    return facts


def _object_facts(thing: ObjectSpec, world: WorldSpec, robot: RobotSpec) -> list[Fact]:
    facts: list[Fact] = []
    if thing.on is not None:
        room = world.room_of(thing.on)
        if room is not None:
            facts.append(Fact(Pred.IN_ROOM, (thing.id, room)))
        facts.append(Fact(Pred.IS_PLACED, (thing.id, thing.on)))
    elif thing.held_by is not None and thing.held_by != robot.id:
        facts.append(Fact(Pred.IS_HELD, (thing.id, thing.held_by)))
    if thing.graspable:
        facts.append(Fact(Pred.GRASPABLE, (thing.id,)))
    if thing.colour is not None:
        facts.append(Fact(Pred.COLOUR, (thing.id, thing.colour)))
    if thing.size is not None:
        facts.append(Fact(Pred.SIZE, (thing.id, thing.size)))
    if thing.owner is not None:
        facts.append(Fact(Pred.OWNER, (thing.id, thing.owner)))
    return facts
