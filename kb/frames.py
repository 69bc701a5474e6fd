"""Action frames and modifiers: what the parser hands to goal generation.

A frame is the paper's action(Actor, Action, Object, Source, Goal); every slot holds a
KB type name ("apple", "table"), a KB entity id ("mary", "kitchen_table") or the word
"speaker" for the person talking, and None for an empty slot (the paper's NIL).
The JSON shape is the one of DESIGN.md and is produced and read only here.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any

NAME_PATTERN = re.compile(r"^[a-z][a-z0-9_]*$")
SPEAKER = "speaker"
ROBOT = "robot"


class FrameError(ValueError):
    """A frame or modifier that cannot be used; the message is for a person."""


class Action(StrEnum):
    """The action primitives every verb maps to."""

    GET = "get"
    """Fetch an object so the actor holds it (take, grasp, pick up, grab)."""
    GIVE = "give"
    """Hand an object to a person (give, hand, deliver)."""
    BRING = "bring"
    """Get an object and deliver it to the goal (bring, fetch, carry)."""
    MOVE = "move"
    """The actor goes somewhere (go, move, navigate, enter)."""
    FIND = "find"
    """Locate an object or a person (find, look for, locate, search)."""
    PUT = "put"
    """Place an object on a piece of furniture (put, place, leave)."""


class Attr(StrEnum):
    """Modifier attributes (paper Table I)."""

    NUMBER = "number"
    SIZE = "size"
    COLOUR = "colour"
    OWNER = "owner"
    NEGATION = "negation"
    DETERMINER = "determiner"


ModifierValue = int | str | bool


@dataclass(frozen=True)
class Modifier:
    """attr(of, value), e.g. number(apple, 2) or colour(cup, red)."""

    attr: Attr
    of: str
    value: ModifierValue

    def __post_init__(self) -> None:
        _check_name(self.of, "modifier target")
        if self.attr is Attr.NUMBER:
            if isinstance(self.value, bool) or not isinstance(self.value, int):
                raise FrameError(f"a number modifier needs a whole number, not {self.value!r}")
        elif self.attr is Attr.NEGATION:
            if not isinstance(self.value, bool):
                raise FrameError("a negation modifier is true or false")
        elif not isinstance(self.value, str) or not NAME_PATTERN.match(self.value):
            raise FrameError(f"{self.attr.value} modifier value {self.value!r} is not a name")

    def to_json(self) -> dict[str, Any]:
        return {"attr": self.attr.value, "of": self.of, "value": self.value}

    @staticmethod
    def from_json(data: Any) -> Modifier:
        """Return the modifier in a JSON object; FrameError names what is wrong."""
        if not isinstance(data, dict):
            raise FrameError("a modifier must be an object with attr, of and value")
        try:
            attr = Attr(str(data.get("attr")))
        except ValueError:
            known = ", ".join(a.value for a in Attr)
            raise FrameError(f"unknown modifier attribute {data.get('attr')!r} ({known})") from None
        if "of" not in data or "value" not in data:
            raise FrameError("a modifier needs 'of' and 'value'")
        return Modifier(attr, str(data["of"]), data["value"])


@dataclass(frozen=True)
class Frame:
    """action(Actor, Action, Object, Source, Goal) plus the modifiers of its words."""

    action: Action
    actor: str = ROBOT
    object: str | None = None
    source: str | None = None
    goal: str | None = None
    modifiers: tuple[Modifier, ...] = field(default_factory=tuple)
    then: bool = False
    """True when the person said this is done after the frames before it ("give me the
    water, then the apple"): the paper's frames carry their relationships, and order
    is one a person states."""

    def __post_init__(self) -> None:
        _check_name(self.actor, "actor")
        for slot in ("object", "source", "goal"):
            value = getattr(self, slot)
            if value is not None:
                _check_name(value, slot)

    def modifiers_of(self, name: str) -> tuple[Modifier, ...]:
        """Return the modifiers whose target is ``name`` (none when it has none)."""
        return tuple(m for m in self.modifiers if m.of == name)

    def to_json(self) -> dict[str, Any]:
        return {
            "action": self.action.value,
            "actor": self.actor,
            "object": self.object,
            "source": self.source,
            "goal": self.goal,
            "modifiers": [m.to_json() for m in self.modifiers],
            **({"then": True} if self.then else {}),
        }

    @staticmethod
    def from_json(data: Any) -> Frame:
        """Return the frame in a JSON object; FrameError names what is wrong."""
        if not isinstance(data, dict):
            raise FrameError("a frame must be a JSON object")
        try:
            action = Action(str(data.get("action")))
        except ValueError:
            known = ", ".join(a.value for a in Action)
            raise FrameError(f"unknown action {data.get('action')!r} (one of {known})") from None
        modifiers = data.get("modifiers") or []
        if not isinstance(modifiers, list):
            raise FrameError("'modifiers' must be a list")
        actor = data.get("actor") or ROBOT
        return Frame(
            action=action,
            actor=str(actor),
            object=_optional_str(data.get("object")),
            source=_optional_str(data.get("source")),
            goal=_optional_str(data.get("goal")),
            modifiers=tuple(Modifier.from_json(m) for m in modifiers),
            then=data.get("then") is True,
        )


@dataclass(frozen=True)
class Command:
    """What one utterance asks: its frames, and the people it names whom the robot does
    not know yet ("bring a coke to Peter"). Each stranger is taken to be a person of the
    house, somewhere the robot has to look (the open world: a name is someone); each new
    kind, a kind of thing there is, somewhere."""

    frames: tuple[Frame, ...]
    strangers: tuple[str, ...] = ()
    new_kinds: tuple[str, ...] = ()
    """Kinds of things it names that the robot had no word for ("pen"): objects."""

    def __post_init__(self) -> None:
        for name in (*self.strangers, *self.new_kinds):
            _check_name(name, "newcomer")


def frames_from_json(data: Any) -> tuple[Frame, ...]:
    """Return the frames of a JSON list (or of one frame object)."""
    if isinstance(data, dict):
        data = [data]
    if not isinstance(data, list):
        raise FrameError("frames must be a JSON list of frame objects")
    return tuple(Frame.from_json(item) for item in data)


def _optional_str(value: Any) -> str | None:
    return None if value is None else str(value)


def _check_name(value: str, what: str) -> None:
    if not isinstance(value, str) or not NAME_PATTERN.match(value):
        raise FrameError(
            f"{what} {value!r} is not a known kind of name (lower case letters, digits, _)"
        )
