"""Which KB thing a detection is, and the state one fold of observations keeps.

A specific object (its own perception label) is the KB entity with that label; similar
objects share their type as label and are told apart by type, place, size, colour and
owner (paper section VII): the object the current step is about first, then those
believed at that place, then those assumed there. A thing in someone's hands that one
quality was seen otherwise of is still that thing; one the KB has lost track of, or is
losing in this very fold, and seen elsewhere is that thing found again. A KB fact is
never overwritten by a detection of a different thing.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import TypeVar

from kb.facts import Fact, Pred
from kb.frames import ROBOT
from kb.robot import Detection
from kb.snapshot import Entity, KnowledgeSnapshot
from kb.store import KnowledgeBase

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
            seen=unique(self.seen + other.seen),
            new=unique(self.new + other.new),
            gone=unique(self.gone + other.gone),
            searched=unique(self.searched + other.searched),
            removed=unique(self.removed + other.removed),
        )


T = TypeVar("T")


def unique(items: tuple[T, ...]) -> tuple[T, ...]:
    return tuple(dict.fromkeys(items))


@dataclass
class FoldState:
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
            unique(tuple(self.searched)),
            tuple(self.removed),
        )


def match(state: FoldState, det: Detection) -> str | None:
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


def _found_again(state: FoldState, det: Detection, candidates: list[str]) -> str | None:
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
        guessed = not entity.assumed and not has_place(snapshot, thing, believed_only=True)
        placeless = not has_place(snapshot, thing)
        return (placeless or leaving or guessed) and rooms <= {det.room}

    found = [c for c in candidates if lost(c)]
    return found[0] if len(found) == 1 else None


def _held_anyway(state: FoldState, det: Detection) -> str | None:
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


def _owned_assumed(state: FoldState, det: Detection) -> str | None:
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


def has_place(snapshot: KnowledgeSnapshot, thing: str, believed_only: bool = False) -> bool:
    facts = snapshot.believed_facts()
    facts = facts if believed_only else facts | snapshot.assumed_facts()
    return any(f.pred in _WHERE and f.args[0] == thing for f in facts)
