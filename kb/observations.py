"""Fold what the robot observed into the KB: beliefs with time, new entities, absences.

Detections name things in the robot's words. A specific object (its own perception
label) is the KB entity with that label; similar objects share their type as label and
are told apart by type, place and size (paper section VII), preferring the object the
current step is about, then those believed at that place, then those assumed there.
Anything unmatched gets a freshly minted id. A place in ``searched`` was seen whole, so
what the KB puts there and perception did not see is not there: the fact is retracted
(belief or assumption), and an assumed or similar thing left with no place is removed.
All of one fold runs in one KB transaction: a fault leaves the KB as it was.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from typing import TypeVar

from kb.facts import ID_PATTERN, Fact, FactError, Pred
from kb.frames import ROBOT
from kb.robot import Detection, Observation
from kb.snapshot import Entity, KnowledgeSnapshot
from kb.store import KnowledgeBase, KnowledgeBaseError

_WHERE = (Pred.IS_PLACED, Pred.IS_HELD, Pred.IN_HAND)


def perception_label(entity: Entity) -> str:
    """Return what perception calls ``entity``: its own label if specific, else its type."""
    if entity.name and not entity.assumed:
        return entity.name.replace(" ", "_")
    return entity.type


@dataclass(frozen=True)
class Folded:
    """What one fold changed: ids seen and minted, facts shown false, places searched."""

    seen: tuple[str, ...] = ()
    new: tuple[str, ...] = ()
    gone: tuple[Fact, ...] = ()
    searched: tuple[str, ...] = ()
    removed: tuple[str, ...] = ()
    """Entities forgotten: assumed or similar things found missing with no place left."""

    def merge(self, other: Folded) -> Folded:
        return Folded(
            seen=_unique(self.seen + other.seen),
            new=_unique(self.new + other.new),
            gone=_unique(self.gone + other.gone),
            searched=_unique(self.searched + other.searched),
            removed=_unique(self.removed + other.removed),
        )


T = TypeVar("T")


def _unique(items: tuple[T, ...]) -> tuple[T, ...]:
    return tuple(dict.fromkeys(items))


@dataclass
class _Fold:
    kb: KnowledgeBase
    snapshot: KnowledgeSnapshot
    focus: tuple[str, ...]
    seen_at: dict[str, set[str]]
    """Place -> ids seen on it in any observation of this fold (not only this one)."""
    looked_over: frozenset[str] = frozenset()
    """Places some observation of this fold saw whole."""
    matched: set[str] = field(default_factory=set)
    seen: list[str] = field(default_factory=list)
    new: list[str] = field(default_factory=list)
    gone: list[Fact] = field(default_factory=list)
    searched: list[str] = field(default_factory=list)
    removed: list[str] = field(default_factory=list)
    misseen: set[str] = field(default_factory=set)
    """Things matched though a quality was seen otherwise: that quality is not kept."""

    @cached_property
    def owners(self) -> dict[str, set[str | None]]:
        """Thing -> the people it belongs to (believed or assumed), once per fold."""
        owners: dict[str, set[str | None]] = {}
        for fact in self.snapshot.believed_facts() | self.snapshot.assumed_facts():
            if fact.pred is Pred.OWNER:
                owners.setdefault(str(fact.args[0]), set()).add(str(fact.args[1]))
        return owners

    def result(self) -> Folded:
        return Folded(
            tuple(self.seen),
            tuple(self.new),
            tuple(self.gone),
            _unique(tuple(self.searched)),
            tuple(self.removed),
        )


def fold(
    kb: KnowledgeBase, observations: Iterable[Observation], focus: Sequence[str] = ()
) -> Folded:
    """Record ``observations`` (one step's, in any order) in ``kb`` in one transaction.

    ``focus`` names the objects the current step is about: a similar detection at
    their place is taken to be them. A thing seen on a place in any of the
    observations is not taken for missing when another look at the place, earlier or
    later, misses it (something in front hid it). What the gripper holds is left to
    ``reconcile_holding``. Raises KnowledgeBaseError only for a fault of the KB
    itself, and then nothing of this fold is kept.
    """
    total = Folded()
    seen_at: dict[str, set[str]] = {}
    looked: list[tuple[str, float]] = []
    ordered = sorted(observations, key=lambda o: o.time)
    looked_over = frozenset(p for o in ordered for p in o.searched)
    with kb.transaction():
        for observation in ordered:
            state = _Fold(kb, kb.snapshot(), tuple(focus), seen_at, looked_over)
            _fold_one(state, observation)
            looked.extend((place, observation.time) for place in observation.searched)
            total = total.merge(state.result())
        # Absences last: a coke hidden behind another in one look and seen in the next
        # is the same coke, not one gone and a new one found.
        state = _Fold(kb, kb.snapshot(), tuple(focus), seen_at)
        for place, time in looked:
            if _known(state, place):
                _fold_absence(state, place, time)
        total = total.merge(state.result())
    return total


def reconcile_holding(kb: KnowledgeBase, observation: Observation) -> tuple[Fact, ...]:
    """The gripper reports what it holds: forget a believed grasp it does not report.

    Return the inHand facts forgotten (none when the report agrees with the KB).
    """
    gone: list[Fact] = []
    with kb.transaction():
        snapshot = kb.snapshot()
        held = list(observation.holding)
        for fact in sorted(f for f in snapshot.believed_facts() if f.pred is Pred.IN_HAND):
            thing, gripper = str(fact.args[0]), str(fact.args[1])
            entity = snapshot.entities.get(thing)
            label = perception_label(entity) if entity is not None else thing
            if label in held:
                held.remove(label)
            else:
                kb.believe(Fact(Pred.EMPTY, (gripper,)), observation.time)
                gone.append(fact)
    return tuple(gone)


def _fold_one(state: _Fold, obs: Observation) -> None:
    kb, time = state.kb, obs.time
    if _known(state, obs.robot_room):
        kb.believe(Fact(Pred.IN_ROOM, (ROBOT, obs.robot_room)), time)
    if obs.robot_near is not None and _known(state, obs.robot_near):
        kb.believe(Fact(Pred.IS_NEAR, (ROBOT, obs.robot_near)), time)
    elif obs.robot_near is None:
        for fact in _believed(state.snapshot, Pred.IS_NEAR, ROBOT):
            kb.retract(fact, time)
    for door, is_open in obs.doors:
        if _known(state, door):
            if is_open:
                kb.believe(Fact(Pred.OPEN, (door,)), time)
            else:
                kb.retract(Fact(Pred.OPEN, (door,)), time)
    for detection in obs.detections:
        _fold_detection(state, detection, time)


def _known(state: _Fold, thing: str | None) -> bool:
    return thing is not None and (thing == ROBOT or thing in state.snapshot.entities)


def _believed(snapshot: KnowledgeSnapshot, pred: Pred, subject: str) -> list[Fact]:
    return sorted(f for f in snapshot.believed_facts() if f.pred is pred and f.args[0] == subject)


def _fold_detection(state: _Fold, det: Detection, time: float) -> None:
    types = state.snapshot.types
    if det.type not in types or not ID_PATTERN.match(det.label):
        return  # perception's word for something the KB has no type for
    if types.is_a(det.type, "human"):
        _fold_person(state, det, time)
    elif types.is_a(det.type, "object"):
        _fold_object(state, det, time)


def _fold_person(state: _Fold, det: Detection, time: float) -> None:
    kb = state.kb
    person = next(
        (
            e.id
            for e in state.snapshot.entities.values()
            if state.snapshot.types.is_a(e.type, "human")
            and (e.id == det.label or e.name.lower().replace(" ", "_") == det.label)
        ),
        None,
    )
    if person is None:
        # Someone the robot never met: known from now on by what perception calls them.
        entity = kb.add_entity(det.type, id_hint=det.label, name=det.label, time=time)
        state.new.append(entity.id)
        person = entity.id
    if person in state.matched:
        return
    state.seen.append(person)
    state.matched.add(person)
    if det.near is not None and _known(state, det.near):
        kb.believe(Fact(Pred.IS_NEAR, (person, det.near)), time)
    if _known(state, det.room):
        kb.believe(Fact(Pred.IN_ROOM, (person, det.room)), time)


def _fold_object(state: _Fold, det: Detection, time: float) -> None:
    kb = state.kb
    thing = _match(state, det)
    if thing is None:
        specific = det.label != det.type
        name = det.label.replace("_", " ") if specific else ""
        entity = kb.add_entity(det.type, id_hint=det.label, name=name, time=time)
        thing = entity.id
        state.new.append(thing)
        if _type_is_graspable(state.snapshot, det.type):
            kb.believe(Fact(Pred.GRASPABLE, (thing,)), time)
    elif state.snapshot.entities[thing].assumed:
        # someone's thing the robot assumed, seen by its own label: called so from now on
        named = det.label != det.type and not state.snapshot.entities[thing].name
        kb.confirm_entity(thing, time, name=det.label.replace("_", " ") if named else None)
    state.seen.append(thing)
    state.matched.add(thing)
    if det.on is not None:
        state.seen_at.setdefault(det.on, set()).add(thing)
    for fact in _object_facts(state, thing, det):
        try:
            kb.believe(fact, time)
        except KnowledgeBaseError:
            continue  # a place or person the KB does not know: the rest still counts


def _type_is_graspable(snapshot: KnowledgeSnapshot, type_name: str) -> bool:
    """Return True unless the known things of this type are all not graspable."""
    peers = [e.id for e in snapshot.of_type(type_name) if not e.assumed]
    believed = snapshot.believed_facts()
    return not peers or any(Fact(Pred.GRASPABLE, (p,)) in believed for p in peers)


def _object_facts(state: _Fold, thing: str, det: Detection) -> list[Fact]:
    facts: list[Fact] = []
    try:
        if det.on is not None and _known(state, det.on):
            facts.append(Fact(Pred.IS_PLACED, (thing, det.on)))
        elif det.held_by is not None and det.held_by != ROBOT and _known(state, det.held_by):
            facts.append(Fact(Pred.IS_HELD, (thing, det.held_by)))
        elif det.held_by is None and _known(state, det.room):
            facts.append(Fact(Pred.IN_ROOM, (thing, det.room)))
        misseen = thing in state.misseen  # a quality seen otherwise never overwrites
        if det.size is not None and not misseen:
            facts.append(Fact(Pred.SIZE, (thing, det.size)))
        if det.colour is not None and not misseen:
            facts.append(Fact(Pred.COLOUR, (thing, det.colour)))
        if det.owner is not None and _known(state, det.owner):
            facts.append(Fact(Pred.OWNER, (thing, det.owner)))
    except FactError:
        pass  # a colour or size word that is not an id: keep what was valid
    return facts


def _match(state: _Fold, det: Detection) -> str | None:
    """Return the KB id of the detected object, or None for a thing never seen."""
    snapshot = state.snapshot
    if det.label != det.type:
        for entity_id, entity in snapshot.entities.items():
            if entity_id not in state.matched and (
                entity_id == det.label or perception_label(entity) == det.label
            ):
                return entity_id
        return _owned_assumed(state, det)
    # someone's thing (owner believed or assumed) fits only a detection showing it
    # theirs: any cup is not Alex's cup
    owners = state.owners
    candidates = [
        e.id
        for e in snapshot.entities.values()
        if e.id not in state.matched
        and perception_label(e) == e.type
        and snapshot.types.is_a(det.type, e.type)
        and _fits(snapshot, e.id, Pred.SIZE, det.size)
        and _fits(snapshot, e.id, Pred.COLOUR, det.colour)
        and det.owner in owners.get(e.id, {det.owner})
    ]
    at_place = [c for c in candidates if _is_at(snapshot, c, det)]
    believed_facts = snapshot.believed_facts()

    def rank(thing: str) -> tuple[int, int, str]:
        believed = det.on is not None and Fact(Pred.IS_PLACED, (thing, det.on)) in believed_facts
        return (0 if thing in state.focus else 1, 0 if believed else 1, thing)

    if at_place:
        return min(at_place, key=rank)
    return _held_anyway(state, det) or _found_again(state, det, candidates)


def _found_again(state: _Fold, det: Detection, candidates: list[str]) -> str | None:
    """Return the one fitting thing the KB has lost track of (not where it was believed,
    no place left but, at most, the room it is seen in), or is losing now (its place
    seen whole without it): the remote taken from the sofa and seen on the table is
    that remote, not a second one. None when no such thing, or more than one, fits."""
    snapshot = state.snapshot
    facts = snapshot.believed_facts() | snapshot.assumed_facts()

    def lost(thing: str) -> bool:
        rooms = {  # the room it was seen in, if any: a guess of where it went is no place
            str(f.args[1])
            for f in snapshot.believed_facts()
            if f.pred is Pred.IN_ROOM and f.args[0] == thing
        }
        places = {str(f.args[1]) for f in facts if f.pred is Pred.IS_PLACED and f.args[0] == thing}
        # or about to be: its place seen whole in this fold, and it not on it
        leaving = bool(places) and all(
            p in state.looked_over and thing not in state.seen_at.get(p, set()) for p in places
        )
        # a thing once seen whose only place now is a guess (the planner's next try)
        entity = snapshot.entities[thing]
        guessed = not entity.assumed and not _has_place(snapshot, thing, believed_only=True)
        placeless = not _has_place(snapshot, thing)
        return (placeless or leaving or guessed) and rooms <= {det.room}

    found = [c for c in candidates if lost(c)]
    return found[0] if len(found) == 1 else None


def _held_anyway(state: _Fold, det: Detection) -> str | None:
    """Return the thing a person is believed to hold that a detection in their hands is,
    though one quality was seen otherwise (a hand hides part of it, and its colour
    shifts): the book handed to Jamie is no new book. None when no single one fits."""
    if det.held_by is None or det.held_by == ROBOT:
        return None
    snapshot = state.snapshot
    held = [
        e.id for e in snapshot.entities.values()
        if e.id not in state.matched and snapshot.types.is_a(det.type, e.type)
        and Fact(Pred.IS_HELD, (e.id, det.held_by)) in snapshot.believed_facts()
    ]
    fitting = {
        thing: _fits(snapshot, thing, Pred.SIZE, det.size)
        + _fits(snapshot, thing, Pred.COLOUR, det.colour)
        for thing in held
    }
    best = max(fitting.values(), default=0)
    chosen = [thing for thing, fits in fitting.items() if fits == best]
    if len(chosen) != 1 or best < 1:
        return None
    state.misseen.add(chosen[0])
    return chosen[0]


def _owned_assumed(state: _Fold, det: Detection) -> str | None:
    """Return the assumed thing of the owner's a personal thing seen turns out to be
    ("Alex's cup", assumed, and a cup with Alex's name on it), or None."""
    if det.owner is None:
        return None
    snapshot = state.snapshot
    owned = sorted(
        e.id
        for e in snapshot.entities.values()
        if e.assumed and e.id not in state.matched
        and snapshot.types.is_a(det.type, e.type)
        and det.owner in state.owners.get(e.id, ())
    )
    return owned[0] if owned else None


def _fits(snapshot: KnowledgeSnapshot, thing: str, pred: Pred, seen: str | None) -> bool:
    """Return False if the KB gives ``thing`` another colour (size) than the one seen:
    the blue cup seen is not the red cup the robot holds, and never overwrites it."""
    if seen is None:
        return True
    known = [
        f for f in (*snapshot.believed_facts(), *snapshot.assumed_facts())
        if f.pred is pred and f.args[0] == thing
    ]
    return not known or any(f.args[1] == seen for f in known)


def _is_at(snapshot: KnowledgeSnapshot, thing: str, det: Detection) -> bool:
    """Return True if the KB puts ``thing`` where ``det`` was seen (believed or assumed)."""
    facts = snapshot.believed_facts() | snapshot.assumed_facts()
    if det.on is not None:
        return Fact(Pred.IS_PLACED, (thing, det.on)) in facts
    if det.held_by is not None:
        return Fact(Pred.IS_HELD, (thing, det.held_by)) in facts
    return False


def _fold_absence(state: _Fold, place: str, time: float) -> None:
    kb = state.kb
    snapshot = kb.snapshot()
    facts = sorted(
        f
        for f in snapshot.believed_facts() | snapshot.assumed_facts()
        if f.pred is Pred.IS_PLACED
        and f.args[1] == place
        and f.args[0] not in state.matched
        and f.args[0] not in state.seen_at.get(place, set())
    )
    for fact in facts:
        kb.retract(fact, time)
        state.gone.append(fact)
    kb.mark_searched(place)
    state.searched.append(place)
    after = kb.snapshot()
    for fact in facts:
        thing = str(fact.args[0])
        entity = after.entities.get(thing)
        if entity is None or perception_label(entity) != entity.type or thing in state.focus:
            # Specific things exist somewhere: keep them, without a place. What the step
            # is about (the coke just picked up) is the step's business.
            continue
        if not _has_place(after, thing):
            kb.remove_entity(thing, time)
            state.removed.append(thing)


def _has_place(snapshot: KnowledgeSnapshot, thing: str, believed_only: bool = False) -> bool:
    facts = snapshot.believed_facts()
    facts = facts if believed_only else facts | snapshot.assumed_facts()
    return any(f.pred in _WHERE and f.args[0] == thing for f in facts)
