"""What the user tells the robot goes into the KB as assumptions (Source.TOLD).

"the coke is in the kitchen", "Mary is in the bedroom", "she is my sister, she is in
the guest bedroom": where things and people are, and who a new person is.
"""

from __future__ import annotations

from chatbot.nlu.answers import Statement
from kb.facts import Fact, Pred
from kb.lexicon import Sense
from kb.snapshot import Entity, Source
from kb.store import KnowledgeBase

MAX_TOLD_COUNT = 5
"""At most this many assumed instances from one statement ("there are 3 apples ...")."""


def assume_place(kb: KnowledgeBase, thing: str, place: Sense, person: bool) -> None:
    """Assume ``thing`` is at ``place``: in the room, near / on the furniture."""
    on_furniture = Pred.IS_NEAR if person else Pred.IS_PLACED
    pred = Pred.IN_ROOM if place.top == "room" else on_furniture
    kb.assume(Fact(pred, (thing, place.name)), Source.TOLD)


def learn_statement(kb: KnowledgeBase, statement: Statement) -> list[str] | None:
    """Return the ids a statement was about, after assuming it; None if it is not usable."""
    thing = statement.thing.sense
    if thing.top == "human" and thing.is_entity:
        assume_place(kb, thing.name, statement.place, person=True)
        return [thing.name]
    if thing.top != "object":
        return None
    told = told_objects(kb, statement)
    for entity_id in told:
        assume_place(kb, entity_id, statement.place, person=False)
    return told


def told_objects(kb: KnowledgeBase, statement: Statement) -> list[str]:
    """Return the entities a statement is about: the one known, or new assumed ones."""
    thing = statement.thing
    known = kb.snapshot().of_type(thing.sense.name)
    count = min(thing.number or 1, MAX_TOLD_COUNT)
    if len(known) == 1 and count == 1:
        return [known[0].id]
    made = []
    for _ in range(count):
        entity = kb.add_entity(thing.sense.name, assumed=True)
        # graspable is a property of the kind (the world file gives it to every object
        # by default), not something to see; the planner needs it as a plain fact
        kb.believe(Fact(Pred.GRASPABLE, (entity.id,)), kb.now)
        for pred, value in ((Pred.COLOUR, thing.colour), (Pred.SIZE, thing.size)):
            if value is not None:
                kb.assume(Fact(pred, (entity.id, value)), Source.TOLD)
        made.append(entity.id)
    return made


def introduce_person(
    kb: KnowledgeBase, name: str, gender: str | None, place: Sense | None
) -> Entity:
    """Return a new person the user described ("Lisa", she, in the guest bedroom)."""
    person = kb.add_entity(gender or "human", id_hint=name, name=name.capitalize())
    if gender is not None:
        kb.assume(Fact(Pred.GENDER, (person.id, gender)), Source.TOLD)
    if place is not None:
        assume_place(kb, person.id, place, person=True)
    return person
