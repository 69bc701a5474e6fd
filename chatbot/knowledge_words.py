"""Facts in words for the knowledge panel and /kb: "the blue book is on the bookshelf".

Things are named as the robot names them ("the blue book", "Mary's book"); where two
are named alike, each gets its number among them ("the coke (2 of 2)") so that two
cokes stay two lines a person can tell apart, with no id in sight. People are named,
furniture and rooms get "the".
"""

from __future__ import annotations

from asp.view import KnowledgeView
from kb.facts import Fact, Pred
from kb.snapshot import KnowledgeSnapshot

_RELATIONS = {
    Pred.IN_ROOM: "is in",
    Pred.IS_NEAR: "is near",
    Pred.IS_PLACED: "is on",
    Pred.IS_HELD: "is held by",
    Pred.OWNER: "belongs to",
}
_PROPERTIES = {Pred.COLOUR, Pred.SIZE, Pred.GENDER}


STATIC = frozenset({Pred.DOOR, Pred.PLACEMENT, Pred.GRASPABLE, Pred.GENDER})
"""Facts of the house's make that nobody needs listed (doors, placements, graspable)."""


def known_in_words(snapshot: KnowledgeSnapshot) -> tuple[list[str], list[str]]:
    """Return what the robot has seen and what it assumes (with why), each sorted: the
    knowledge panel's and the recording's lines, the things named once for all."""
    names = _thing_names(snapshot)
    believed = sorted(
        fact_words(b.fact, snapshot, names) for b in snapshot.beliefs if b.fact.pred not in STATIC
    )
    assumed = sorted(
        f"{fact_words(a.fact, snapshot, names)} ({a.source.value})" for a in snapshot.assumptions
    )
    return believed, assumed


def fact_words(
    fact: Fact, snapshot: KnowledgeSnapshot, things: dict[str, str] | None = None
) -> str:
    """Return a fact as a short sentence; a fact of an unexpected shape as written.

    ``things``: the words of each thing (_thing_names), when many facts are named."""
    things = _thing_names(snapshot) if things is None else things
    names = [_name(str(arg), snapshot, things) for arg in fact.args]
    if fact.pred in _RELATIONS and len(names) == 2:
        return f"{names[0]} {_RELATIONS[fact.pred]} {names[1]}"
    if fact.pred in _PROPERTIES and len(names) == 2:
        return f"{names[0]} is {fact.args[1]}"
    if fact.pred is Pred.EMPTY and names:
        return f"the robot's {fact.args[0]} is empty"
    if fact.pred is Pred.IN_HAND and len(names) == 2:
        return f"{names[0]} is in the robot's {fact.args[1]}"
    if fact.pred is Pred.OPEN and names:
        return f"{names[0]} is open"
    return str(fact)


def _name(thing: str, snapshot: KnowledgeSnapshot, things: dict[str, str]) -> str:
    if thing == "robot":
        return "the robot"
    entity = snapshot.entities.get(thing)
    if entity is None:
        return thing.replace("_", " ")
    types = snapshot.types
    if types.is_a(entity.type, "human"):
        return entity.name or thing.replace("_", " ").title()
    if types.is_a(entity.type, "object"):
        return things.get(thing, thing.replace("_", " "))
    return "the " + entity.label


def _thing_names(snapshot: KnowledgeSnapshot) -> dict[str, str]:
    """Return each thing's words, numbered where several share them."""
    view = KnowledgeView(snapshot)
    said: dict[str, list[str]] = {}
    for entity_id, entity in sorted(snapshot.entities.items()):
        if snapshot.types.is_a(entity.type, "object"):
            said.setdefault(view.label(entity_id), []).append(entity_id)
    names = {}
    for words, ids in said.items():
        for n, entity_id in enumerate(ids, 1):
            names[entity_id] = words if len(ids) == 1 else f"{words} ({n} of {len(ids)})"
    return names
