"""Which facts cannot hold together: the rules that keep the robot's beliefs consistent.

A thing is in one place: an object is placed on one piece of furniture, or held by one
person, or in the robot's gripper (held by the robot *and* in one gripper); something
held is in no room (Table III: pickup deletes inRoom); everything is in one room and
near one place; a gripper holds one object or is empty; colour, size, owner and gender
have one value each. Facts about different things never conflict, except through a
gripper.
"""

from __future__ import annotations

from collections.abc import Iterable

from kb.facts import Fact, Pred

_LOCATION = frozenset({Pred.IS_PLACED, Pred.IS_HELD, Pred.IN_HAND})
_FUNCTIONAL = frozenset(
    {Pred.IN_ROOM, Pred.IS_NEAR, Pred.COLOUR, Pred.SIZE, Pred.OWNER, Pred.GENDER}
)


def conflicts(new: Fact, old: Fact, robots: frozenset[str]) -> bool:
    """Return True if ``old`` cannot hold once ``new`` does; ``robots`` are robot ids."""
    if new == old:
        return False
    if _gripper_clash(new, old) or _gripper_clash(old, new):
        return True
    if new.args[0] != old.args[0]:
        return False
    if new.pred in _FUNCTIONAL and old.pred == new.pred:
        return True
    if {new.pred, old.pred} <= _LOCATION:
        return not _held_by_robot_in_gripper(new, old, robots)
    held_and_in_room = {new.pred, old.pred} & {Pred.IS_HELD, Pred.IN_HAND}
    return bool(held_and_in_room) and Pred.IN_ROOM in (new.pred, old.pred)


def conflicting(new: Fact, facts: Iterable[Fact], robots: frozenset[str]) -> tuple[Fact, ...]:
    """Return the facts that ``new`` rules out, in their given order."""
    return tuple(old for old in facts if conflicts(new, old, robots))


def _gripper_clash(a: Fact, b: Fact) -> bool:
    """Return True if ``a`` puts an object in a gripper that ``b`` says is otherwise."""
    if a.pred is not Pred.IN_HAND:
        return False
    gripper = a.args[1]
    if b.pred is Pred.EMPTY:
        return b.args[0] == gripper
    return b.pred is Pred.IN_HAND and b.args[1] == gripper and b.args[0] != a.args[0]


def _held_by_robot_in_gripper(a: Fact, b: Fact, robots: frozenset[str]) -> bool:
    """Return True for the one compatible pair: isHeld(O, robot) with inHand(O, G)."""
    held, in_hand = (a, b) if a.pred is Pred.IS_HELD else (b, a)
    return held.pred is Pred.IS_HELD and in_hand.pred is Pred.IN_HAND and held.args[1] in robots
