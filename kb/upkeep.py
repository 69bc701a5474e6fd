"""Believing a fact and keeping the beliefs consistent around it.

A new belief replaces the older beliefs it rules out (kb/consistency.py), confirms the
assumption it equals, drops the assumptions it contradicts, and draws two easy
consequences: what is on or near a place is in that place's room, and a gripper whose
object went elsewhere is empty. Runs inside the KnowledgeBase's transaction.
"""

from __future__ import annotations

from kb.consistency import conflicts
from kb.facts import Fact, FactArg, Pred
from kb.history import Event
from kb.tables import ASSUMPTIONS, BELIEFS, Tables

_PLACED_OR_NEAR = (Pred.IS_PLACED, Pred.IS_NEAR)


def believe(
    tables: Tables, fact: Fact, time: float, robots: frozenset[str], because: Fact | None = None
) -> None:
    """Store ``fact`` as seen at ``time`` and restore consistency around it."""
    freed: list[FactArg] = []
    for old in tables.facts_touching(BELIEFS, _touched(fact)):
        if not conflicts(fact, old, robots):
            continue
        tables.delete(BELIEFS, old)
        tables.log(Event.FORGOTTEN, time, fact=old, detail=f"replaced by {fact}")
        if old.pred is Pred.IN_HAND:
            freed.extend(_gripper_freed(old, fact))
            _forget_robot_holding(tables, old, fact, time, robots)
    detail = f"follows from {because}" if because is not None else ""
    if tables.insert_belief(fact, time):
        tables.log(Event.BELIEVED, time, fact=fact, detail=detail)
    _settle_assumptions(tables, fact, time, robots)
    for gripper in freed:
        if not tables.facts_touching(BELIEFS, (gripper,)):
            believe(tables, Fact(Pred.EMPTY, (gripper,)), time, robots, because=fact)
    if fact.pred in _PLACED_OR_NEAR:
        _believe_room_of(tables, fact, time, robots)
    elif fact.pred is Pred.IN_ROOM:
        _forget_places_in_other_rooms(tables, fact, time)


def _touched(fact: Fact) -> tuple[FactArg, ...]:
    """Return the ids whose facts ``fact`` may conflict with (its subject, its gripper)."""
    return fact.args[:2] if fact.pred is Pred.IN_HAND else fact.args[:1]


def _gripper_freed(old: Fact, new: Fact) -> list[FactArg]:
    """Return [G] if dropping inHand(O, G) for ``new`` leaves G with nothing in it."""
    gripper = old.args[1]
    refills = new.pred is Pred.IN_HAND and new.args[1] == gripper
    return [] if refills or new == Fact(Pred.EMPTY, (gripper,)) else [gripper]


def _forget_robot_holding(
    tables: Tables, old: Fact, new: Fact, time: float, robots: frozenset[str]
) -> None:
    """An object that left the gripper for no stated place is no longer held by the robot."""
    thing = old.args[0]
    if new.args[0] == thing:
        return  # the new fact says where it went; the conflict rules handled isHeld
    for robot in sorted(robots):
        held = Fact(Pred.IS_HELD, (thing, robot))
        if tables.delete(BELIEFS, held):
            tables.log(Event.FORGOTTEN, time, fact=held, detail=f"replaced by {new}")


def _settle_assumptions(tables: Tables, fact: Fact, time: float, robots: frozenset[str]) -> None:
    for assumed in tables.facts_touching(ASSUMPTIONS, _touched(fact)):
        if assumed == fact:
            tables.delete(ASSUMPTIONS, assumed)
            tables.log(Event.CONFIRMED, time, fact=assumed, detail="seen")
        elif conflicts(fact, assumed, robots):
            tables.delete(ASSUMPTIONS, assumed)
            tables.log(Event.DROPPED, time, fact=assumed, detail=f"contradicted by {fact}")


def _believe_room_of(tables: Tables, fact: Fact, time: float, robots: frozenset[str]) -> None:
    """What is on or near a place is in the room the place is in."""
    thing, place = fact.args
    room = tables.room_of(str(place))
    in_room = None if room is None else Fact(Pred.IN_ROOM, (thing, room))
    if in_room is not None and not tables.has(BELIEFS, in_room):
        believe(tables, in_room, time, robots, because=fact)


def _forget_places_in_other_rooms(tables: Tables, fact: Fact, time: float) -> None:
    """Something in room R is not on or near a place believed to be in another room."""
    thing, room = fact.args
    for table, event in ((BELIEFS, Event.FORGOTTEN), (ASSUMPTIONS, Event.DROPPED)):
        for old in tables.facts_touching(table, (thing,)):
            if old.pred not in _PLACED_OR_NEAR or old.args[0] != thing:
                continue
            place_room = tables.room_of(str(old.args[1]))
            if place_room is not None and place_room != room:
                tables.delete(table, old)
                tables.log(event, time, fact=old, detail=f"{thing} is in {room}")
