"""Fold what the robot observed into the KB: beliefs with time, new entities, absences.

Detections name things in the robot's words; kb/matching.py says which KB thing each
is. Anything unmatched gets a freshly minted id. A place in ``searched`` was seen
whole, so what the KB puts there and perception did not see is not there: the fact
is retracted (belief or assumption), and an assumed or similar thing left with no
place is removed. All of one fold runs in one KB transaction: a fault leaves the KB
as it was.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from kb.facts import ID_PATTERN, Fact, FactError, Pred
from kb.frames import ROBOT
from kb.matching import Folded, FoldState, has_place, match, perception_label
from kb.robot import Detection, Observation
from kb.snapshot import KnowledgeSnapshot
from kb.store import KnowledgeBase, KnowledgeBaseError

__all__ = ["Folded", "fold", "perception_label", "reconcile_holding"]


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
            state = FoldState(kb, kb.snapshot(), tuple(focus), seen_at, looked_over)
            _fold_one(state, observation)
            looked.extend((place, observation.time) for place in observation.searched)
            total = total.merge(state.result())
        # Absences last: a coke hidden behind another in one look and seen in the next
        # is the same coke, not one gone and a new one found.
        state = FoldState(kb, kb.snapshot(), tuple(focus), seen_at)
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


def _fold_one(state: FoldState, obs: Observation) -> None:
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


def _known(state: FoldState, thing: str | None) -> bool:
    return thing is not None and (thing == ROBOT or thing in state.snapshot.entities)


def _believed(snapshot: KnowledgeSnapshot, pred: Pred, subject: str) -> list[Fact]:
    return sorted(f for f in snapshot.believed_facts() if f.pred is pred and f.args[0] == subject)


def _fold_detection(state: FoldState, det: Detection, time: float) -> None:
    types = state.snapshot.types
    if det.type not in types or not ID_PATTERN.match(det.label):
        return  # perception's word for something the KB has no type for
    if types.is_a(det.type, "human"):
        _fold_person(state, det, time)
    elif types.is_a(det.type, "object"):
        _fold_object(state, det, time)


def _fold_person(state: FoldState, det: Detection, time: float) -> None:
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


def _fold_object(state: FoldState, det: Detection, time: float) -> None:
    kb = state.kb
    thing = match(state, det)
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


def _object_facts(state: FoldState, thing: str, det: Detection) -> list[Fact]:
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


def _fold_absence(state: FoldState, place: str, time: float) -> None:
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
        if not has_place(after, thing):
            kb.remove_entity(thing, time)
            state.removed.append(thing)


