"""A read-only picture of what the robot knows, handed from the KB to the planner.

Beliefs are facts the robot saw (with the time it saw them); assumptions are facts it
was told or guessed (with their source) and has not confirmed. The planner works on a
snapshot, never on the live store, so a plan is always made from one consistent state.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from enum import StrEnum
from types import MappingProxyType

from kb.facts import Fact, check_id
from kb.kinds import NEW_KIND_PARENT
from kb.types import TypeHierarchy


class Source(StrEnum):
    """Where an assumption came from."""

    TOLD = "told"
    """A person said so."""
    GUESSED = "guessed"
    """The robot made it up to have somewhere to look (Algorithm 1, replanning)."""
    HISTORY = "history"
    """Seen in an earlier task, so perhaps no longer true."""
    GOAL = "goal"
    """Implied by the command itself ("the cup from the living table")."""


@dataclass(frozen=True)
class Entity:
    """A thing the robot knows of: a minted id, its type, and its display name."""

    id: str
    type: str
    name: str = ""
    assumed: bool = False
    """True for instances the robot only assumes exist (Algorithm 1)."""

    def __post_init__(self) -> None:
        check_id(self.id)
        check_id(self.type)

    @property
    def label(self) -> str:
        return self.name or self.id.replace("_", " ")


@dataclass(frozen=True)
class Belief:
    fact: Fact
    time: float


@dataclass(frozen=True)
class Assumption:
    fact: Fact
    source: Source
    time: float = 0.0


def _empty_entities() -> Mapping[str, Entity]:
    return MappingProxyType({})


@dataclass(frozen=True)
class KnowledgeSnapshot:
    """Everything the planner may use, at one moment."""

    types: TypeHierarchy = field(default_factory=TypeHierarchy)
    entities: Mapping[str, Entity] = field(default_factory=_empty_entities)
    beliefs: frozenset[Belief] = frozenset()
    assumptions: frozenset[Assumption] = frozenset()
    speaker: str | None = None
    searched: frozenset[str] = frozenset()
    """Places searched in the current task: no new assumption may go there."""

    def __post_init__(self) -> None:
        for entity_id, entity in self.entities.items():
            if entity_id != entity.id:
                raise ValueError(f"entity keyed {entity_id!r} has id {entity.id!r}")
            self.types.require(entity.type)

    def believed_facts(self) -> frozenset[Fact]:
        return frozenset(b.fact for b in self.beliefs)

    def assumed_facts(self) -> frozenset[Fact]:
        return frozenset(a.fact for a in self.assumptions)

    def of_type(self, type_name: str) -> tuple[Entity, ...]:
        """Return the entities whose type is ``type_name`` or below it, sorted by id."""
        return tuple(
            e for _, e in sorted(self.entities.items()) if self.types.is_a(e.type, type_name)
        )

    def kinds(self) -> dict[str, str]:
        """Return the type of every entity, by id."""
        return {e.id: e.type for e in self.entities.values()}

    def is_a(self, entity_id: str, type_name: str) -> bool:
        entity = self.entities.get(entity_id)
        return entity is not None and self.types.is_a(entity.type, type_name)


def with_strangers(
    snapshot: KnowledgeSnapshot, names: tuple[str, ...]
) -> tuple[KnowledgeSnapshot, dict[str, str]]:
    """Return the snapshot with a person for each name the robot has not met, and the
    id each name got (the name itself where it is free, as the house calls them).

    For planning only (``semplan plan`` reads its KB and never writes it); a task that
    runs adds them to its KB the same way (chatbot.nlu.teach.introduce_person).
    """
    entities = dict(snapshot.entities)
    ids: dict[str, str] = {}
    for name in names:
        entity_id, n = name, 1
        while entity_id in entities:
            n += 1
            entity_id = f"{name}_{n}"
        entities[entity_id] = Entity(entity_id, "human", name.capitalize())
        ids[name] = entity_id
    return replace(snapshot, entities=MappingProxyType(entities)), ids


def with_kinds(snapshot: KnowledgeSnapshot, kinds: tuple[str, ...]) -> KnowledgeSnapshot:
    """Return the snapshot knowing the kinds of things a person named that it did not
    (each a kind of object; for planning only, as with_strangers)."""
    if not kinds:
        return snapshot
    return replace(snapshot, types=snapshot.types.with_kinds({k: NEW_KIND_PARENT for k in kinds}))
