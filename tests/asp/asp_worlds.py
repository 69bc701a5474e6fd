"""Tiny hand-made worlds for the planner tests, written as KnowledgeSnapshots."""

from __future__ import annotations

from collections.abc import Iterable
from types import MappingProxyType

from kb.facts import Fact
from kb.snapshot import Assumption, Belief, Entity, KnowledgeSnapshot, Source


def fact(pred: str, *args: str) -> Fact:
    return Fact.of(pred, *args)


def snapshot(
    entities: Iterable[tuple[str, str] | tuple[str, str, str]],
    beliefs: Iterable[Fact],
    assumptions: Iterable[Fact] = (),
    speaker: str | None = None,
    searched: Iterable[str] = (),
) -> KnowledgeSnapshot:
    """Return a snapshot of (id, type[, name]) entities and the facts given."""
    made = {}
    for entry in entities:
        name = entry[2] if len(entry) == 3 else ""
        made[entry[0]] = Entity(entry[0], entry[1], name)
    return KnowledgeSnapshot(
        entities=MappingProxyType(made),
        beliefs=frozenset(Belief(f, 0.0) for f in beliefs),
        assumptions=frozenset(Assumption(f, Source.TOLD) for f in assumptions),
        speaker=speaker,
        searched=frozenset(searched),
    )


def two_rooms(
    extra_entities: Iterable[tuple[str, str] | tuple[str, str, str]] = (),
    extra_beliefs: Iterable[Fact] = (),
    assumptions: Iterable[Fact] = (),
    door_open: bool = True,
    searched: Iterable[str] = (),
) -> KnowledgeSnapshot:
    """Return a study (desk) and a kitchen (table, fridge) joined by one door.

    The robot stands at the desk with an empty hand; Jamie, the speaker, is there too.
    """
    entities = [
        ("robot", "robot"),
        ("study", "room"),
        ("kitchen", "room"),
        ("door1", "door"),
        ("desk", "desk"),
        ("kitchen_table", "table"),
        ("fridge", "fridge"),
        ("jamie", "male", "Jamie"),
        *extra_entities,
    ]
    beliefs = [
        fact("door", "door1", "study", "kitchen"),
        fact("inRoom", "desk", "study"),
        fact("inRoom", "kitchen_table", "kitchen"),
        fact("inRoom", "fridge", "kitchen"),
        fact("placement", "desk"),
        fact("placement", "kitchen_table"),
        fact("placement", "fridge"),
        fact("inRoom", "robot", "study"),
        fact("isNear", "robot", "desk"),
        fact("empty", "hand"),
        fact("inRoom", "jamie", "study"),
        fact("isNear", "jamie", "desk"),
        *extra_beliefs,
    ]
    if door_open:
        beliefs.append(fact("open", "door1"))
    return snapshot(entities, beliefs, assumptions, speaker="jamie", searched=searched)


def coke_on(place: str, room: str, coke: str = "coke1") -> tuple[list[tuple[str, str]], list[Fact]]:
    """Return the entity and facts of a coke the robot saw on ``place``."""
    return [(coke, "coke")], [
        fact("isPlaced", coke, place),
        fact("inRoom", coke, room),
        fact("graspable", coke),
    ]
