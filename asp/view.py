"""An indexed, read-only view of a KnowledgeSnapshot for goal making and Algorithm 1.

Built once per planning request so that looking up where a thing is, what is in a
room or how far a room is costs a dictionary access, whatever the size of the house.
"""

from __future__ import annotations

from collections import defaultdict, deque
from collections.abc import Iterable
from dataclasses import dataclass, field, replace
from functools import cached_property

from kb.facts import Fact, Pred
from kb.frames import ROBOT
from kb.lexicon import phrase_of
from kb.snapshot import Entity, KnowledgeSnapshot


@dataclass(frozen=True)
class KnowledgeView:
    """Indexes over one snapshot: facts by predicate and first argument."""

    snapshot: KnowledgeSnapshot
    _believed: dict[tuple[Pred, str], list[Fact]] = field(init=False, repr=False)
    _assumed: dict[tuple[Pred, str], list[Fact]] = field(init=False, repr=False)
    _by_pred: dict[Pred, list[Fact]] = field(init=False, repr=False)
    _facts: frozenset[Fact] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        believed: dict[tuple[Pred, str], list[Fact]] = defaultdict(list)
        assumed: dict[tuple[Pred, str], list[Fact]] = defaultdict(list)
        by_pred: dict[Pred, list[Fact]] = defaultdict(list)
        for belief in self.snapshot.beliefs:
            fact = belief.fact
            believed[(fact.pred, str(fact.args[0]))].append(fact)
            by_pred[fact.pred].append(fact)
        for assumption in self.snapshot.assumptions:
            fact = assumption.fact
            assumed[(fact.pred, str(fact.args[0]))].append(fact)
        # Sorted so that every choice made from these lists is the same on every run
        # (by_pred is sorted when read: most of its lists are never looked at).
        for index in (believed, assumed):
            for facts in index.values():
                if len(facts) > 1:
                    facts.sort()
        object.__setattr__(self, "_believed", dict(believed))
        object.__setattr__(self, "_assumed", dict(assumed))
        object.__setattr__(self, "_by_pred", dict(by_pred))
        object.__setattr__(
            self, "_facts", self.snapshot.believed_facts() | self.snapshot.assumed_facts()
        )

    def known(self, fact: Fact) -> bool:
        """Return True if the fact is believed or assumed."""
        return fact in self._facts

    def entity(self, entity_id: str) -> Entity | None:
        return self.snapshot.entities.get(entity_id)

    def is_a(self, entity_id: str, type_name: str) -> bool:
        if entity_id == ROBOT:
            return type_name == "robot"
        return self.snapshot.is_a(entity_id, type_name)

    def believed(self, pred: Pred, subject: str) -> list[Fact]:
        """Return the believed facts pred(subject, ...), sorted."""
        return self._believed.get((pred, subject), [])

    def assumed(self, pred: Pred, subject: str) -> list[Fact]:
        """Return the assumed facts pred(subject, ...), sorted."""
        return self._assumed.get((pred, subject), [])

    def believed_of(self, pred: Pred) -> list[Fact]:
        """Return every believed fact of ``pred``, sorted."""
        return sorted(self._by_pred.get(pred, []))

    @cached_property
    def _by_type(self) -> dict[str, list[Entity]]:
        index: dict[str, list[Entity]] = defaultdict(list)
        for entity in self.snapshot.entities.values():
            index[entity.type].append(entity)
        return dict(index)

    def of_type(self, type_name: str) -> tuple[Entity, ...]:
        """Return the entities of ``type_name`` or below it, sorted by id."""
        found = [
            e for t in self.snapshot.types.descendants(type_name) for e in self._by_type.get(t, [])
        ]
        return tuple(sorted(found, key=lambda e: e.id))

    @cached_property
    def _rooms(self) -> tuple[str, ...]:
        return tuple(e.id for e in self.of_type("room"))

    @cached_property
    def _furniture(self) -> tuple[str, ...]:
        return tuple(e.id for e in self.of_type("furniture") if not self.is_a(e.id, "door"))

    def rooms(self) -> tuple[str, ...]:
        return self._rooms

    def furniture(self) -> tuple[str, ...]:
        """Return the furniture that is not a door, sorted by id."""
        return self._furniture

    def doors(self) -> tuple[Fact, ...]:
        return tuple(self.believed_of(Pred.DOOR))

    def room_of(self, thing: str) -> str | None:
        """Return the believed room of a thing, or None when it is not known."""
        rooms = self.believed(Pred.IN_ROOM, thing)
        return str(rooms[0].args[1]) if rooms else None

    def is_placement(self, furniture: str) -> bool:
        return bool(self.believed(Pred.PLACEMENT, furniture))

    def in_room(self, room: str) -> tuple[str, ...]:
        """Return the non-door furniture in ``room``, sorted by id."""
        return tuple(f for f in self.furniture() if self.room_of(f) == room)

    def grippers(self) -> tuple[str, ...]:
        """Return the robot's grippers: what empty(G) and inHand(O, G) talk about."""
        found = {str(f.args[0]) for f in self.believed_of(Pred.EMPTY)}
        found |= {str(f.args[1]) for f in self.believed_of(Pred.IN_HAND)}
        return tuple(sorted(found))

    def room_distances(self, start: str | None) -> dict[str, int]:
        """Return door hops from ``start`` to every room reachable (doors open or not)."""
        if start is None:
            return {}
        links: dict[str, set[str]] = defaultdict(set)
        for door in self.doors():
            a, b = str(door.args[1]), str(door.args[2])
            links[a].add(b)
            links[b].add(a)
        distance = {start: 0}
        queue = deque([start])
        while queue:
            room = queue.popleft()
            for nxt in sorted(links[room]):
                if nxt not in distance:
                    distance[nxt] = distance[room] + 1
                    queue.append(nxt)
        return distance

    def labels(self, ids: Iterable[str], last: str = "and") -> str:
        """Return 'the kitchen table and the fridge' (or ``last`` instead of 'and')."""
        names = [self.label(i) for i in ids]
        if len(names) <= 1:
            return "".join(names)
        return ", ".join(names[:-1]) + f" {last} " + names[-1]

    def label(self, entity_id: str) -> str:
        entity = self.entity(entity_id)
        if entity is None:
            return entity_id.replace("_", " ")
        if self.is_a(entity_id, "human") and entity.name:
            return entity.name
        if self.is_a(entity_id, "object"):
            return self._thing_words(entity_id, entity.type)
        if self.is_a(entity_id, "door"):
            return self._door_words(entity_id) or "the " + entity.label
        if entity.label == phrase_of(entity.type) and len(self.of_type(entity.type)) > 1:
            room = self.room_of(entity_id)  # "the bed in the bedroom", beside the guest bed
            if room is not None and room != entity_id:
                return f"the {entity.label} in {self.label(room)}"
        return "the " + entity.label

    def _door_words(self, door: str) -> str | None:
        """Return "the door between the kitchen and the study" (a door by its rooms, never
        its id "door_study_kitchen"), or None if the KB says no rooms of it."""
        # (by the index: a scan of every belief for each door took 0.3 s of a plan
        # in a house of 5,000 things; the first fact sorted, the same on every run)
        for fact in self.believed(Pred.DOOR, door)[:1]:
            rooms = [self.label(str(r)) for r in fact.args[1:]]
            return f"the door between {rooms[0]} and {rooms[1]}"
        return None

    def spoken_entities(self) -> dict[str, Entity]:
        """Return the entities with each thing named as the robot says it ("blue book",
        "Mary's book"), for text built from entity names (chatbot/nlu/describe.py)."""
        spoken = dict(self.snapshot.entities)
        for entity_id, entity in spoken.items():
            if self.is_a(entity_id, "object") and not entity.assumed:
                words = self._thing_words(entity_id, entity.type).removeprefix("the ")
                spoken[entity_id] = replace(entity, name=words)
            elif self.is_a(entity_id, "door"):
                words = (self._door_words(entity_id) or "").removeprefix("the ")
                spoken[entity_id] = replace(entity, name=words or entity.name)
            elif self.is_a(entity_id, "furniture"):  # "bed in the bedroom", by the guest bed
                words = self.label(entity_id).removeprefix("the ")
                if words != entity.label:
                    spoken[entity_id] = replace(entity, name=words)
        return spoken

    def _thing_words(self, thing: str, kind: str) -> str:
        """Return "Mary's book", "the blue book", "the big box" or "the cup": a thing by
        what the person can tell it by, never its id ("book1")."""
        noun = kind.replace("_", " ")
        owners = self._quality(Pred.OWNER, thing)
        if owners:
            owner = self.entity(owners[0])
            return f"{owner.name if owner and owner.name else owners[0]}'s {noun}"
        for pred in (Pred.COLOUR, Pred.SIZE):
            said = self._quality(pred, thing)
            if said:
                return f"the {said[0]} {noun}"
        return f"the {noun}"

    def _quality(self, pred: Pred, thing: str) -> list[str]:
        return [str(f.args[1]) for f in (*self.believed(pred, thing), *self.assumed(pred, thing))]


def spoken(snapshot: KnowledgeSnapshot) -> dict[str, Entity]:
    """Return the snapshot's entities with each thing named as the robot says it."""
    return KnowledgeView(snapshot).spoken_entities()
