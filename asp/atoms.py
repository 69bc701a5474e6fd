"""Atoms of a planning state and the patterns action models are written in.

A state is a frozenset of atoms: facts (kb.facts.Fact) and assumptions (Assumed).
Pattern arguments that start with an upper-case letter are variables; the rest are
constants (``robot``).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from enum import StrEnum

from kb.facts import ARITY, PREDICATES, Fact, FactArg, Pred

RIGID_PREDS = frozenset(p for p, info in PREDICATES.items() if info.rigid)
"""Predicates no action changes: they are checked once, when actions are grounded."""


class ActionModelError(ValueError):
    """A malformed action model or a grounding that does not fit it."""


@dataclass(frozen=True, order=True)
class Assumed:
    """assume(fact): the robot was told or guessed the fact and has not seen it."""

    fact: Fact

    def __str__(self) -> str:
        return f"assume({self.fact})"


Atom = Fact | Assumed
"""One element of a planning state."""

State = frozenset[Atom]


def fact_of(atom: Atom) -> Fact:
    """Return the fact an atom is about (the fact itself, or what is assumed)."""
    return atom.fact if isinstance(atom, Assumed) else atom


def is_rigid(atom: Atom) -> bool:
    """Return True for atoms no action can change (types aside, these are static)."""
    return isinstance(atom, Fact) and atom.pred in RIGID_PREDS


class Kind(StrEnum):
    """What a parameter ranges over; the problem says which ids each kind holds."""

    ROOM = "room"
    """A room."""
    DOOR = "door"
    """A door between two rooms."""
    FURNITURE = "furniture"
    """Furniture that is not a door: somewhere to go, look or put things."""
    PLACE = "place"
    """Somewhere the robot can stand next to: furniture or a person."""
    HUMAN = "human"
    """A person."""
    OBJECT = "object"
    """A movable object."""
    GRIPPER = "gripper"
    """One of the robot's grippers (a plain id from the robot spec)."""


def is_variable(term: str) -> bool:
    return term[:1].isupper()


@dataclass(frozen=True)
class Pattern:
    """pred(args) over variables and constants; ``assumed`` wraps it in assume(...)."""

    pred: Pred
    args: tuple[str, ...]
    assumed: bool = False

    def __post_init__(self) -> None:
        if len(self.args) != ARITY[self.pred]:
            raise ActionModelError(f"{self.pred.value} takes {ARITY[self.pred]} arguments")

    @property
    def variables(self) -> frozenset[str]:
        return frozenset(a for a in self.args if is_variable(a))

    @property
    def rigid(self) -> bool:
        return not self.assumed and self.pred in RIGID_PREDS

    def ground(self, binding: Mapping[str, FactArg]) -> Atom:
        """Return the atom with every variable replaced; ActionModelError if one is free."""
        try:
            args = tuple(binding[a] if is_variable(a) else a for a in self.args)
        except KeyError as missing:
            raise ActionModelError(f"variable {missing} of {self} is not bound") from None
        fact = Fact(self.pred, args)
        return Assumed(fact) if self.assumed else fact

    def match(self, atom: Atom, binding: Mapping[str, FactArg]) -> dict[str, FactArg] | None:
        """Return ``binding`` extended so that this pattern is ``atom``, or None."""
        if isinstance(atom, Assumed) != self.assumed:
            return None
        fact = fact_of(atom)
        if fact.pred is not self.pred:
            return None
        extended = dict(binding)
        for term, value in zip(self.args, fact.args, strict=True):
            if not is_variable(term):
                if term != value:
                    return None
            elif extended.setdefault(term, value) != value:
                return None
        return extended

    def __str__(self) -> str:
        text = f"{self.pred.value}({','.join(self.args)})"
        return f"assume({text})" if self.assumed else text


def pat(pred: str, *args: str, assumed: bool = False) -> Pattern:
    """Return Pattern(Pred(pred), args): shorthand for writing the models below."""
    return Pattern(Pred(pred), args, assumed)


@dataclass(frozen=True)
class When:
    """A conditional effect: for every match of ``condition`` in the state before the
    action, add (or, with ``delete``, remove) ``effect``."""

    condition: Pattern
    effect: Pattern
    delete: bool = False

    def __str__(self) -> str:
        sign = "not " if self.delete else ""
        return f"{sign}{self.effect} if {self.condition}"
