"""Facts: ground atoms over KB ids, the currency between the KB, the planner and the sim.

A fact is pred(arg, ...) with a predicate from the fixed vocabulary below and
arguments that are KB ids (``^[a-z][a-z0-9_]*$``) or small whole numbers. Anything
else is refused here, so user words can never turn into ASP program text downstream.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass
from enum import StrEnum
from types import MappingProxyType

ID_PATTERN = re.compile(r"^[a-z][a-z0-9_]{0,63}$")


class FactError(ValueError):
    """A fact that cannot exist; the message is for a person."""


class Pred(StrEnum):
    """The fluents and properties of the domain (paper section V, Table III)."""

    IN_ROOM = "inRoom"  # inRoom(X, R)
    IS_NEAR = "isNear"  # isNear(X, L): robot or person next to furniture / person
    IS_PLACED = "isPlaced"  # isPlaced(O, F): object on or in furniture
    IS_HELD = "isHeld"  # isHeld(O, H): object held by a person or the robot
    IN_HAND = "inHand"  # inHand(O, G): object in gripper G
    EMPTY = "empty"  # empty(G)
    DOOR = "door"  # door(D, R1, R2)
    OPEN = "open"  # open(D)
    GRASPABLE = "graspable"  # graspable(O)
    PLACEMENT = "placement"  # placement(F): objects can be put on F
    COLOUR = "colour"  # colour(O, C)
    SIZE = "size"  # size(O, S)
    OWNER = "owner"  # owner(O, H)
    GENDER = "gender"  # gender(H, G)
    BLOCKED = "blocked"  # blocked(D): a door the robot found it could not pass


@dataclass(frozen=True)
class PredInfo:
    """What the rest of the system needs to know of a predicate, in one table."""

    arity: int
    entities: tuple[int, ...]
    """The argument positions that name entities of the KB (the rest are values:
    colours, sizes, genders, grippers)."""
    rigid: bool = False
    """No action changes it: the planner checks it once, when actions are grounded."""


PREDICATES: Mapping[Pred, PredInfo] = MappingProxyType(
    {
        Pred.IN_ROOM: PredInfo(2, (0, 1)),
        Pred.IS_NEAR: PredInfo(2, (0, 1)),
        Pred.IS_PLACED: PredInfo(2, (0, 1)),
        Pred.IS_HELD: PredInfo(2, (0, 1)),
        Pred.IN_HAND: PredInfo(2, (0,)),
        Pred.EMPTY: PredInfo(1, ()),
        Pred.DOOR: PredInfo(3, (0, 1, 2), rigid=True),
        Pred.OPEN: PredInfo(1, (0,)),
        Pred.GRASPABLE: PredInfo(1, (0,), rigid=True),
        Pred.PLACEMENT: PredInfo(1, (0,), rigid=True),
        Pred.COLOUR: PredInfo(2, (0,), rigid=True),
        Pred.SIZE: PredInfo(2, (0,), rigid=True),
        Pred.OWNER: PredInfo(2, (0, 1), rigid=True),
        Pred.GENDER: PredInfo(2, (0,), rigid=True),
        Pred.BLOCKED: PredInfo(1, (0,)),
    }
)

ARITY: Mapping[Pred, int] = MappingProxyType({p: i.arity for p, i in PREDICATES.items()})

FactArg = str | int


@dataclass(frozen=True, order=True)
class Fact:
    """pred(args...), e.g. Fact(Pred.IS_PLACED, ("coke1", "cupboard"))."""

    pred: Pred
    args: tuple[FactArg, ...]

    def __post_init__(self) -> None:
        if not isinstance(self.pred, Pred):
            try:
                object.__setattr__(self, "pred", Pred(self.pred))
            except ValueError:
                raise FactError(f"unknown predicate {self.pred!r}") from None
        if len(self.args) != ARITY[self.pred]:
            raise FactError(f"{self.pred.value} takes {ARITY[self.pred]} arguments")
        for arg in self.args:
            check_arg(arg)

    def __str__(self) -> str:
        return f"{self.pred.value}({','.join(str(a) for a in self.args)})"

    @staticmethod
    def of(pred: str, *args: FactArg) -> Fact:
        """Return Fact(pred, args), validating both."""
        return Fact(Pred(pred) if pred in Pred._value2member_map_ else _bad_pred(pred), args)


def check_id(value: object) -> str:
    """Return ``value`` if it is a valid KB id; raise FactError otherwise."""
    if not isinstance(value, str) or not ID_PATTERN.match(value):
        raise FactError(f"{value!r} is not a valid id (lower case letters, digits, _)")
    return value


def check_arg(value: object) -> FactArg:
    """Return a valid fact argument: a KB id or a whole number from 0 to 10^6."""
    if isinstance(value, bool):
        raise FactError("a fact argument cannot be true or false")
    if isinstance(value, int):
        if not 0 <= value <= 1_000_000:
            raise FactError(f"number {value} is out of range")
        return value
    return check_id(value)


def _bad_pred(pred: str) -> Pred:
    raise FactError(f"unknown predicate {pred!r}")
