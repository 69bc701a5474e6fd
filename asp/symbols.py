"""The only place that builds clingo Symbols, and reads them back.

Every argument is a validated KB id or a small number (kb.facts refuses anything
else), so a Symbol made here is always a plain constant term: no user text can turn
into program text on the way to clingo.
"""

from __future__ import annotations

import re

from clingo import Function, Number, Symbol, SymbolType

from asp.actions import Assumed, Atom
from kb.facts import Fact, FactArg, FactError, Pred, check_arg

_NAME = re.compile(r"^[a-z][A-Za-z0-9]*$")


class SymbolError(ValueError):
    """A symbol that is not one of ours (a bug, never user input)."""


def constant(value: FactArg) -> Symbol:
    """Return the Symbol of one id or number, validated again on the way in."""
    value = check_arg(value)
    return Number(value) if isinstance(value, int) else Function(value)


def name(value: str) -> Symbol:
    """Return the Symbol of one of our own names: an action or a predicate (camelCase)."""
    if not _NAME.match(value):
        raise SymbolError(f"{value!r} is not an action or predicate name")
    return Function(value)


def fact_symbol(fact: Fact) -> Symbol:
    return Function(fact.pred.value, [constant(a) for a in fact.args])


def atom_symbol(atom: Atom) -> Symbol:
    """Return pred(args) for a fact and assume(pred(args)) for an assumption."""
    if isinstance(atom, Assumed):
        return Function("assume", [fact_symbol(atom.fact)])
    return fact_symbol(atom)


INPUTS = frozenset(
    {"fact", "holds", "dom", "can", "goal", "cand", "order", "said", "twin", "hop", "dist",
     "estimate", "start_bound", "room_travel", "route", "route_door", "waypoint", "after_waypoints",
     "way_after", "way_before"}
)
"""The encoding's input predicates (see asp/encoding.py)."""


def predicate(name: str, *args: Symbol | FactArg) -> Symbol:
    """Return name(args) for one of the encoding's input predicates."""
    if name not in INPUTS:
        raise SymbolError(f"{name!r} is not an input of the encoding")
    return Function(name, [a if isinstance(a, Symbol) else constant(a) for a in args])


def action_symbol(action: str, args: tuple[str, ...]) -> Symbol:
    return Function(name(action).name, [constant(a) for a in args])


def symbol_arg(symbol: Symbol) -> FactArg:
    if symbol.type is SymbolType.Number:
        return symbol.number
    if symbol.type is SymbolType.Function and not symbol.arguments:
        return symbol.name
    raise SymbolError(f"{symbol} is not an id or a number")


def symbol_fact(symbol: Symbol) -> Fact:
    try:
        return Fact(Pred(symbol.name), tuple(symbol_arg(a) for a in symbol.arguments))
    except (ValueError, FactError) as error:
        raise SymbolError(f"{symbol} is not a fact: {error}") from None


def symbol_atom(symbol: Symbol) -> Atom:
    """Return the fact or assumption a symbol stands for; SymbolError if neither."""
    if symbol.type is SymbolType.Function and symbol.name == "assume":
        if len(symbol.arguments) != 1:
            raise SymbolError(f"{symbol} is not an assumption")
        return Assumed(symbol_fact(symbol.arguments[0]))
    return symbol_fact(symbol)


def symbol_action(symbol: Symbol) -> tuple[str, tuple[str, ...]]:
    """Return (name, args) of an action term such as moveTo(sofa,living_room)."""
    args = tuple(str(symbol_arg(a)) for a in symbol.arguments)
    return symbol.name, args
