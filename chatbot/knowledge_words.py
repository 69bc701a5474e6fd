"""Facts in words for the knowledge panel and /kb: "coke 1 is on the cupboard".

Objects keep their ids (read as words) so that two cokes stay two lines a person can
tell apart; people are named, furniture and rooms get "the".
"""

from __future__ import annotations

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


def fact_words(fact: Fact, snapshot: KnowledgeSnapshot) -> str:
    """Return a fact as a short sentence; a fact of an unexpected shape as written."""
    names = [_name(str(arg), snapshot) for arg in fact.args]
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


def _name(thing: str, snapshot: KnowledgeSnapshot) -> str:
    if thing == "robot":
        return "the robot"
    entity = snapshot.entities.get(thing)
    if entity is None:
        return thing.replace("_", " ")
    types = snapshot.types
    if types.is_a(entity.type, "human"):
        return entity.name or thing.replace("_", " ").title()
    if types.is_a(entity.type, "object"):
        return thing.replace("_", " ")
    return "the " + entity.label
