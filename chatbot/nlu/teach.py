"""What the user tells the robot goes into the KB as assumptions (Source.TOLD).

"the coke is in the kitchen", "Mary is in the bedroom", "her bowl is in the cupboard",
"Lisa is my sister, she is in the guest bedroom": where things and people are, whose
things are, and who a new person is. What a person says of where someone is replaces
what the robot saw of them before (people move; the paper tries the user's word first).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from asp.view import spoken
from chatbot.nlu.coref import Discourse
from chatbot.nlu.mentions import Mention, MentionKind
from chatbot.nlu.rewrite import rename
from chatbot.nlu.statements import Statement, Told
from kb.facts import Fact, Pred
from kb.frames import SPEAKER, Frame
from kb.lexicon import Sense
from kb.lexicon_words import PLURALS_OF_THEIR_OWN
from kb.snapshot import Entity, KnowledgeSnapshot, Source
from kb.store import KnowledgeBase

MAX_TOLD_COUNT = 5
"""At most this many assumed instances from one statement ("there are 3 apples ...")."""
_WHEREABOUTS = (Pred.IN_ROOM, Pred.IS_NEAR, Pred.IS_PLACED)


@dataclass(frozen=True)
class Learned:
    """One fact taken: the ids it was about, the place, and how to say it back."""

    ids: tuple[str, ...]
    place: str | None
    said: str
    """ "the apple is on the counter", "you know Lisa"."""
    person: bool = False
    about: str = ""
    """What the person named: a kind ("coke") or an id ("mary")."""
    owner: str | None = None


@dataclass
class Lesson:
    """What one statement taught, and what of it could not be used (named back)."""

    learned: list[Learned] = field(default_factory=list)
    unclear: list[str] = field(default_factory=list)


def assume_place(kb: KnowledgeBase, thing: str, place: Sense, person: bool) -> None:
    """Assume ``thing`` is at ``place`` (in the room, near / on the furniture), in place of
    where it was seen or said to be before."""
    on_furniture = Pred.IS_NEAR if person else Pred.IS_PLACED
    pred = Pred.IN_ROOM if place.top == "room" else on_furniture
    new = Fact(pred, (thing, place.name))
    snapshot = kb.snapshot()
    for fact in snapshot.believed_facts():
        if fact.pred in _WHEREABOUTS and fact.args[0] == thing and fact != new:
            kb.retract(fact)
    for fact in snapshot.assumed_facts():
        if fact.pred in _WHEREABOUTS and fact.args[0] == thing and fact != new:
            kb.drop_assumption(fact)
    kb.assume(new, Source.TOLD)


def learn(kb: KnowledgeBase, statement: Statement) -> Lesson:
    """Assume every fact of a statement; return what was learned and what was unclear."""
    lesson = Lesson()
    for kind in statement.new_kinds:
        kb.learn_kind(kind)
    ids_of: list[tuple[str, ...]] = []
    for told in statement.facts:
        earlier = ids_of[told.same_as] if told.same_as is not None else ()
        ids_of.append(earlier)
        if told.unknown is not None:
            word = told.unknown
            lesson.unclear.append(f"I don't know the word '{word}', so I can't remember that.")
            continue
        place = _place_of(kb.snapshot(), told)
        if told.place is not None and place is None:
            lesson.unclear.append(_which_place(kb.snapshot(), told))
            continue
        if told.new_name is not None or (told.thing and told.thing.sense.top == "human"):
            learned = _learn_person(kb, told, place)
        else:
            learned = _learn_thing(kb, told, place, earlier)
        if learned is None:
            lesson.unclear.append(_unclear(told.words))
        else:
            ids_of[-1] = learned.ids
            lesson.learned.append(learned)
    return lesson


def _unclear(words: str) -> str:
    return f"I don't know which place or thing you mean in '{words or 'that'}'."


def _which_place(snapshot: KnowledgeSnapshot, told: Told) -> str:
    """ "the cup is on the table": which table, of those the house has, or none."""
    assert told.place is not None
    kind = told.place.name.replace("_", " ")
    named = spoken(snapshot)  # "bed in the bedroom", beside the guest bed
    options = [named[e.id].name or e.label for e in snapshot.of_type(told.place.name)]
    if not options:
        return f"I don't know any {kind} here, so I can't remember '{told.words}'."
    listed = ", ".join(options[:-1]) + " or " + options[-1] if len(options) > 1 else options[0]
    return f"I didn't take '{told.words}': which {kind} do you mean, the {listed}?"


def _place_of(snapshot: KnowledgeSnapshot, told: Told) -> Sense | None:
    """Return the one room or piece of furniture a fact names; None if it names none or
    several ("the table", "his room")."""
    place = told.place
    if place is None or place.is_entity:
        return place
    own = _own_room(snapshot, told)
    if own is not None:
        return own
    options = list(snapshot.of_type(place.name))
    if told.room is not None:
        believed = snapshot.believed_facts()
        options = [e for e in options if Fact(Pred.IN_ROOM, (e.id, told.room.name)) in believed]
    if len(options) > 1 and place.name in snapshot.entities and told.room is None:
        # "Mary's gone to bed", "the cat is on the bed": what is told is where they are,
        # so the piece the word names is taken, as it was before the word meant the kind
        return Sense(place.name, place.top, True)
    if len(options) != 1:
        return None
    return Sense(options[0].id, place.top, True)


def _own_room(snapshot: KnowledgeSnapshot, told: Told) -> Sense | None:
    """ "Alex is sleeping in his room": the room the person is known or told to be in,
    where "his" / "her" / "their" names the room of the person the fact is about."""
    assert told.place is not None
    person = told.thing.sense.name if told.thing is not None else None
    if told.thing is not None and told.thing.sense.top != "human":
        person = told.owner  # "it (Alex's cup) should be in his room"
    if person is None or told.place.top != "room" or person not in snapshot.entities:
        return None
    said = told.words.lower().split()
    kind = told.place.name.replace("_", " ").split()[-1]
    if not any(said[i] in ("his", "her", "their") and said[i + 1] == kind
               for i in range(len(said) - 1)):
        return None
    rooms = [str(f.args[1]) for f in (*snapshot.believed_facts(), *snapshot.assumed_facts())
             if f.pred is Pred.IN_ROOM and f.args[0] == person
             and snapshot.is_a(str(f.args[1]), told.place.name)]
    return Sense(rooms[0], "room", True) if len(set(rooms)) == 1 else None


def _learn_person(kb: KnowledgeBase, told: Told, place: Sense | None) -> Learned | None:
    if told.thing is not None and told.thing.sense.name == SPEAKER:
        speaker = kb.speaker
        if speaker is None or place is None:
            return None
        assume_place(kb, speaker, place, person=True)
        said = f"you are {_preposition(told, place)} {_words(place)}"
        return Learned((speaker,), place.name, said, True, speaker)
    if told.thing is not None:
        person = told.thing.sense.name
        if told.gender is not None and not _gender_known(kb, person):
            kb.assume(Fact(Pred.GENDER, (person, told.gender)), Source.TOLD)
    else:
        assert told.new_name is not None
        person = introduce_person(kb, told.new_name, told.gender, None).id
    entity = kb.snapshot().entities[person]
    name = entity.name or person
    if place is None:
        return Learned((person,), None, f"you know {name}", True, person)
    assume_place(kb, person, place, person=True)
    said = f"{name} is {_preposition(told, place)} {_words(place)}"
    return Learned((person,), place.name, said, True, person)


def _gender_known(kb: KnowledgeBase, person: str) -> bool:
    snapshot = kb.snapshot()
    facts = (*snapshot.believed_facts(), *snapshot.assumed_facts())
    return any(f.pred is Pred.GENDER and f.args[0] == person for f in facts)


def _learn_thing(
    kb: KnowledgeBase, told: Told, place: Sense | None, earlier: tuple[str, ...] = ()
) -> Learned | None:
    thing = told.thing
    if thing is None or thing.sense.top != "object":
        return None
    owner = _owner_id(kb, told.owner)
    if told.owner is not None and owner is None:
        return None
    ids = list(earlier) or told_objects(kb, told, owner)
    for entity_id in ids:
        if owner is not None:
            kb.assume(Fact(Pred.OWNER, (entity_id, owner)), Source.TOLD)
        if place is not None:
            assume_place(kb, entity_id, place, person=False)
    what = _thing_words(kb, told, owner if place is not None else None, len(ids))
    if earlier:
        what = "they" if len(ids) > 1 else "it"
    # "the towels are", and "Mary's glasses are" though they are one thing
    verb = "are" if len(ids) > 1 or thing.sense.name in PLURALS_OF_THEIR_OWN else "is"
    about = thing.sense.name
    if place is None:
        said = f"{what} {verb} {_owner_words(kb, owner)}"
        return Learned(tuple(ids), None, said, False, about, owner)
    said = f"{what} {verb} {_preposition(told, place)} {_words(place)}"
    return Learned(tuple(ids), place.name, said, False, about, owner)


def _owner_id(kb: KnowledgeBase, owner: str | None) -> str | None:
    if owner == SPEAKER:
        return kb.speaker
    return owner


_SOME = 2
"""How many things a plural says when it says no number ("the towels"): at least two."""


def told_objects(kb: KnowledgeBase, told: Told, owner: str | None) -> list[str]:
    """Return the entities a fact is about: the one known that fits, or new assumed ones."""
    thing = told.thing
    assert thing is not None
    snapshot = kb.snapshot()
    if thing.sense.is_entity:
        return [thing.sense.name]
    count = min(thing.number or (_SOME if thing.sense.plural else 1), MAX_TOLD_COUNT)
    known = [e for e in snapshot.of_type(thing.sense.name) if _fits(snapshot, e, told, owner)]
    if count == 1 and len(known) == 1:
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


def _fits(snapshot: KnowledgeSnapshot, entity: Entity, told: Told, owner: str | None) -> bool:
    """Return True if a known thing may be the one a fact names (its colour, size, owner)."""
    assert told.thing is not None
    facts = snapshot.believed_facts() | snapshot.assumed_facts()
    wanted = ((Pred.COLOUR, told.thing.colour), (Pred.SIZE, told.thing.size), (Pred.OWNER, owner))
    for pred, value in wanted:
        if value is None:
            continue
        has = [f for f in facts if f.pred is pred and f.args[0] == entity.id]
        if not has and pred is Pred.OWNER:
            continue  # "the red mug is Alex's": whose it is, learnt of the one known
        if not has or all(f.args[1] != value for f in has):
            return False
    return True


def introduce_person(
    kb: KnowledgeBase, name: str, gender: str | None, place: Sense | None
) -> Entity:
    """Return a person the user described ("Lisa", she, in the guest bedroom).

    She gets her name as her id where it is free: the house and perception know her
    by it ("lisa"), so a plan to find her or give her something runs in the house.
    """
    known = [
        e for e in kb.snapshot().entities.values()
        if e.name.lower() == name.lower() and kb.snapshot().types.is_a(e.type, "human")
    ]
    if known:
        person = known[0]
    else:
        person = kb.add_entity(gender or "human", id_hint=name.lower(), name=name.capitalize(),
                               exact=True)
    if gender is not None and not _gender_known(kb, person.id):
        kb.assume(Fact(Pred.GENDER, (person.id, gender)), Source.TOLD)
    if place is not None:
        assume_place(kb, person.id, place, person=True)
    return person


def welcome_newcomers(
    kb: KnowledgeBase,
    frames: tuple[Frame, ...],
    strangers: tuple[str, ...],
    new_kinds: tuple[str, ...],
) -> tuple[Frame, ...]:
    """Learn the kinds of things a command named new, and make each stranger it named a
    person of the KB; return the frames naming the strangers by their ids. The chat and
    `semplan run` both do this before a task: the robot then looks for them like any
    person or thing whose place it does not know."""
    for kind in new_kinds:
        kb.learn_kind(kind)  # "bring me a pen": there are pens, somewhere
    for name in strangers:
        # "bring a coke to Peter in the kitchen": a person not met yet, to look for
        frames = rename(frames, name, introduce_person(kb, name, None, None).id)
    return frames


def _preposition(told: Told, place: Sense) -> str:
    """Return how to say where it is now: "went to the bedroom" -> "in the bedroom"."""
    if told.preposition in (None, "to", "into", "onto", "out in", "down in", "up in", "back in"):
        return "in" if place.top == "room" else "near" if told.new_name or (
            told.thing and told.thing.sense.top == "human"
        ) else "on"
    return told.preposition


def _words(place: Sense) -> str:
    return "the " + place.name.replace("_", " ")


def _thing_words(kb: KnowledgeBase, told: Told, owner: str | None, count: int) -> str:
    assert told.thing is not None
    kind = told.thing.sense.name.replace("_", " ")
    if told.thing.sense.is_entity:
        return "it"
    adjectives = " ".join(a for a in (told.thing.size, told.thing.colour) if a)
    noun = f"{adjectives} {kind}".strip()
    if count > 1:
        # "the towels are on the bed": as many as said, or "the towels" when none was
        noun = f"{count} {noun}s" if told.thing.number else f"{noun}s"
    if owner is not None:
        speaker = kb.speaker
        whose = "your" if owner == speaker else f"{_name(kb, owner)}'s"
        return f"{whose} {noun}"
    return noun if count > 1 and told.thing.number else f"the {noun}"


def _owner_words(kb: KnowledgeBase, owner: str | None) -> str:
    if owner is None:
        return "known"
    return "yours" if owner == kb.speaker else f"{_name(kb, owner)}'s"


def _name(kb: KnowledgeBase, person: str) -> str:
    entity = kb.snapshot().entities.get(person)
    return entity.name if entity is not None and entity.name else person.capitalize()


def remember(discourse: Discourse, lesson: Lesson, snapshot: KnowledgeSnapshot) -> None:
    """Make what was told referents: "The sponge is in the kitchen. Go there and get it."

    The place goes first and the thing last, so "it" and "there" each find theirs.
    """
    for learned in lesson.learned:
        if learned.owner is not None and learned.owner in snapshot.entities:
            gender = _gender_of(snapshot, learned.owner)
            discourse.remember(_mention(MentionKind.ENTITY, learned.owner, "human", gender=gender))
        if learned.place is not None and learned.place in snapshot.entities:
            top = snapshot.types.top(snapshot.entities[learned.place].type)
            discourse.remember(_mention(MentionKind.ENTITY, learned.place, top))
        if learned.person:
            person = learned.ids[0]
            gender = _gender_of(snapshot, person)
            discourse.remember(_mention(MentionKind.ENTITY, person, "human", gender=gender))
            continue
        plural = len(learned.ids) > 1
        thing = _mention(MentionKind.TYPE, learned.about, "object", plural)
        colour, size = (_quality(snapshot, learned.ids[0], p) for p in (Pred.COLOUR, Pred.SIZE))
        owner = None
        if learned.owner is not None:
            owner = _mention(MentionKind.ENTITY, learned.owner, "human")
        if learned.about and learned.about not in snapshot.entities:
            number = len(learned.ids) if plural else None
            discourse.remember(replace(thing, number=number, colour=colour, size=size,
                                       owner=owner))
        # a thing only described (assumed to exist) is referred to by its description,
        # as a command would name it; one seen is referred to as itself
        seen = len(learned.ids) == 1 and not snapshot.entities[learned.ids[0]].assumed
        if seen:
            entity = _mention(MentionKind.ENTITY, learned.ids[0], "object")
            discourse.remember(replace(entity, colour=colour, size=size, owner=owner))


def lesson_text(lesson: Lesson) -> str:
    """Return what the robot says to a statement: what it will remember, what not."""
    parts = []
    if lesson.learned:
        said = [learned.said for learned in lesson.learned]
        listed = said[0] if len(said) == 1 else ", ".join(said[:-1]) + " and " + said[-1]
        parts.append(f"OK, I'll remember that {listed}.")
    parts.extend(lesson.unclear)
    return " ".join(parts)


def _mention(
    kind: MentionKind, name: str, top: str, plural: bool = False, gender: str | None = None
) -> Mention:
    return Mention(kind, name.replace("_", " "), 0, 0, name, top, plural, gender)


def _quality(snapshot: KnowledgeSnapshot, thing: str, pred: Pred) -> str | None:
    for fact in (*snapshot.believed_facts(), *snapshot.assumed_facts()):
        if fact.pred is pred and fact.args[0] == thing:
            return str(fact.args[1])
    return None


def _gender_of(snapshot: KnowledgeSnapshot, person: str) -> str | None:
    for fact in (*snapshot.believed_facts(), *snapshot.assumed_facts()):
        if fact.pred is Pred.GENDER and fact.args[0] == person:
            return str(fact.args[1])
    entity = snapshot.entities.get(person)
    if entity is not None and entity.type in ("female", "male"):
        return entity.type
    return None


def tell_where_to_look(
    kb: KnowledgeBase,
    name: str,
    person: bool,
    count: int,
    place: Sense,
    qualities: tuple[tuple[Pred, str], ...] = (),
) -> list[str]:
    """Assume what a task looks for is at ``place`` (a hint: "it's in the cupboard").

    ``name`` is a known thing or person (its place is replaced) or a kind the robot
    knows nowhere: then ``count`` new assumed instances are made there, always new
    ones, because those a running task assumed for itself are dropped when it ends and
    the hint must steer the task replanned with it. They get the ``qualities`` the task
    asks for (colour, size), or the planner could not use them. Returns the ids.
    """
    snapshot = kb.snapshot()
    if name in snapshot.entities:
        assume_place(kb, name, place, person=person)
        return [name]
    # the same hint said twice is one: those already told to be there count
    there = {Fact(Pred.IN_ROOM if place.top == "room" else Pred.IS_PLACED, (e.id, place.name))
             for e in snapshot.of_type(name) if e.assumed}
    told = [str(a.fact.args[0]) for a in snapshot.assumptions
            if a.source is Source.TOLD and a.fact in there]
    made = told[:count]
    for _ in range(min(max(count, 1), MAX_TOLD_COUNT) - len(made)):
        entity = kb.add_entity(name, assumed=True)
        kb.believe(Fact(Pred.GRASPABLE, (entity.id,)), kb.now)
        for pred, value in qualities:
            kb.assume(Fact(pred, (entity.id, value)), Source.TOLD)
        assume_place(kb, entity.id, place, person=False)
        made.append(entity.id)
    return made
