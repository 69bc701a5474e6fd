"""A person who is not where the robot thought: forget where, so the search starts over.

People move while the robot works. When it looks for someone near a place (findPerson),
goes to them in a room (moveTo) or hands them something (give) and they are not
there, what it believed or was told of where they are is stale, and so is its belief
that it stands next to them. Dropping it (and marking the place looked at as
searched) lets Algorithm 1 assume them at the likeliest place not searched yet, as
for a person never seen (asp/initial_state.py): the robot searches instead of giving
up with the thing still in its hand. What the step itself saw of them stays: that is
where they are now.
"""

from __future__ import annotations

from dataclasses import dataclass

from asp.actions import ROBOT
from kb.facts import Fact, Pred
from kb.snapshot import KnowledgeSnapshot
from kb.store import KnowledgeBase

_WHERE = (Pred.IS_NEAR, Pred.IN_ROOM)


@dataclass(frozen=True)
class Missed:
    """``person`` was not at ``place`` (furniture looked at, or a room gone into)."""

    person: str
    place: str


def missed_person(action: str, args: tuple[str, ...], snapshot: KnowledgeSnapshot) -> Missed | None:
    """Return who a failed step did not find, and where; None if it sought nobody.

    findPerson(H, L) looks for H near L; moveTo(H, R) goes to H in room R; give(O, H, G)
    hands O to H where H was believed to be (near furniture, or in a room).
    """
    if action in ("findPerson", "moveTo") and len(args) == 2:
        person, place = args
    elif action == "give" and len(args) == 3:
        person, place = args[1], _believed_place(args[1], snapshot)
    else:
        return None
    if not place or person not in snapshot.entities or not snapshot.is_a(person, "human"):
        return None
    return Missed(person, place)


def _believed_place(person: str, snapshot: KnowledgeSnapshot) -> str:
    """Return the furniture, else the room, the person is believed at ("" if none)."""
    facts = sorted(f for f in snapshot.believed_facts() if f.args[0] == person)
    near = [str(f.args[1]) for f in facts if f.pred is Pred.IS_NEAR]
    rooms = [str(f.args[1]) for f in facts if f.pred is Pred.IN_ROOM]
    return next(iter(near + rooms), "")


def lose_person(
    kb: KnowledgeBase,
    missed: Missed,
    before: KnowledgeSnapshot,
    now: KnowledgeSnapshot | None = None,
) -> tuple[Fact, ...]:
    """Forget where ``missed.person`` was thought to be; return the facts dropped.

    ``before`` is the KB before the failed step, ``now`` after it was recorded (read
    from ``kb`` when not given). A belief made during the failed step (the person seen
    elsewhere meanwhile) stays. A room the user told of stays while only a place in it
    was missed: the search goes on in that room first. A place looked at becomes
    searched for this task.
    """
    person, place = missed.person, missed.place
    old = {(b.fact, b.time) for b in before.beliefs}
    snapshot = kb.snapshot() if now is None else now
    missed_room = snapshot.is_a(place, "room") if place in snapshot.entities else False
    dropped: list[Fact] = []
    with kb.transaction():
        for belief in sorted(snapshot.beliefs, key=lambda b: str(b.fact)):
            beside = belief.fact == Fact(Pred.IS_NEAR, (ROBOT, person))
            if (beside or _about(belief.fact, person)) and (belief.fact, belief.time) in old:
                kb.retract(belief.fact, kb.now)
                dropped.append(belief.fact)
        for fact in sorted(snapshot.assumed_facts()):
            keep_room = fact.pred is Pred.IN_ROOM and not missed_room
            if _about(fact, person) and not keep_room:
                kb.drop_assumption(fact)
                dropped.append(fact)
        if not missed_room and place in snapshot.entities:
            kb.mark_searched(place)
    return tuple(dropped)


def _about(fact: Fact, person: str) -> bool:
    return fact.pred in _WHERE and fact.args[0] == person
