"""Questions to the robot answered from what it knows, not acted on.

"how many apples do you have", "how many cokes are there", "what's in the fridge",
"is Mary in the kitchen", "have you seen my keys", "where are you", "what can you do".
The answer says what the KB holds and how it knows it (seen, or told); a question
about something it knows nothing of says so. "Where's Mary" is answered here
(``where_answer``) where the robot knows where she is or is busy with a task; idle and
knowing nothing, the dialogue reads it as a find.
"""

from __future__ import annotations

from asp.run.report import join
from asp.view import KnowledgeView
from chatbot.dialogue_acts.remarks import words_of
from chatbot.knowledge_words import fact_words
from chatbot.nlu.answers import Phrase, known_phrases
from chatbot.nlu.wording import CAPABILITIES
from kb.facts import Fact, Pred
from kb.lexicon import Lexicon
from kb.snapshot import KnowledgeSnapshot

_WHEREABOUTS = (Pred.IS_HELD, Pred.IN_HAND, Pred.IS_PLACED, Pred.IS_NEAR, Pred.IN_ROOM)
_HOLDING = frozenset({"have", "holding", "carrying", "got", "hold", "carry"})
_CONTENTS = frozenset({"in", "on", "inside"})


def knowledge_answer(text: str, snapshot: KnowledgeSnapshot, lexicon: Lexicon) -> str | None:
    """Return the answer to a question about what the robot knows; None for another."""
    words = words_of(text)
    phrases = known_phrases(text, lexicon)
    things = [p for p in phrases if p.sense.top in ("object", "human")]
    places = [p for p in phrases if p.sense.top in ("room", "furniture")]
    view = KnowledgeView(snapshot)
    if {"where", "where's"} & set(words) and "you" in words:
        rooms = view.believed(Pred.IN_ROOM, "robot")
        return f"I'm in {view.label(str(rooms[0].args[1]))}." if rooms else None
    kinds_of_place = [p for p in places if not p.sense.is_entity or p.sense.plural]
    if kinds_of_place and (words[:1] in (["which"], ["what"]) or words[:2] == ["how", "many"]):
        return _furniture_of_kind(kinds_of_place[0], view)  # "which beds are there?"
    if words[:2] == ["how", "many"] and things:
        return _how_many(things[0], "you" in words and bool(_HOLDING & set(words)), view)
    if words[:1] in (["what"], ["whats"]) and places and not things and _CONTENTS & set(words):
        return _contents(places[0], view)
    if "you" in words and words[:1] in (["what"], ["whats"]) and {"can", "do"} & set(words):
        return CAPABILITIES
    if things and (words[0] in ("is", "are", "was", "have", "has", "do", "did") or places):
        return _whereabouts(things[0], view)
    return None


def where_answer(
    thing: Phrase, snapshot: KnowledgeSnapshot, busy: bool
) -> tuple[str, list[str]] | None:
    """Return where the robot knows ``thing`` to be and how it knows it, with the ids
    the words may name. None where the words fit several things it knows ("the book":
    which one?), where a person holds it (the reading of a find says who), and, unless
    ``busy`` with a task or a question, where it knows nothing of it (it goes to look)."""
    view = KnowledgeView(snapshot)
    meant = _meant(thing, view)
    if not thing.sense.is_entity and len(meant) > 1:
        return None
    facts = [f for i in meant for p in _WHEREABOUTS
             for f in (*view.believed(p, i), *view.assumed(p, i))]
    if not busy and not facts:
        return None
    if any(f.pred is Pred.IS_HELD and str(f.args[1]) != "robot" for f in facts):
        return None  # "Mary has the coke"
    return _whereabouts(thing, view, meant), meant


def _meant(thing: Phrase, view: KnowledgeView) -> list[str]:
    """Return the ids the phrase may name: the one it names, or those of its kind with
    the colour and size said."""
    name = thing.sense.name
    if thing.sense.is_entity:
        return [name]
    said = [(Pred.COLOUR, thing.colour), (Pred.SIZE, thing.size)]
    return [e.id for e in view.of_type(name)
            if all(v is None or view.known(Fact(p, (e.id, v))) for p, v in said)]


def _how_many(thing: Phrase, held: bool, view: KnowledgeView) -> str:
    kind = thing.sense.name
    noun = kind.replace("_", " ")
    if held:
        mine = [str(f.args[0]) for f in view.believed_of(Pred.IN_HAND)
                if view.is_a(str(f.args[0]), kind)]
        if not mine:
            return f"I'm not holding any {noun}s."
        return f"I'm holding {view.labels(mine)}."
    known = [e.id for e in view.of_type(kind)]
    if not known:
        return f"I don't know of any {noun}s yet; I'd look for them where they usually are."
    count = "one" if len(known) == 1 else str(len(known))
    return f"I know of {count}: {view.labels(known)}."


def _furniture_of_kind(kind: Phrase, view: KnowledgeView) -> str:
    """Return the rooms or furniture of a kind the house has ("the bed in the bedroom
    and the guest bed")."""
    name = kind.sense.name
    entity = view.entity(name) if kind.sense.is_entity else None
    name = entity.type if entity is not None else name  # "beds": the kind of "the bed"
    known = [e.id for e in view.of_type(name)]
    noun = name.replace("_", " ")
    if not known:
        return f"I don't know of any {noun} here."
    if len(known) == 1:
        return f"There is one {noun}: {view.labels(known)}."
    said = [_with_room(k, view) for k in known]
    return f"There are {len(known)} {noun}s: {join(said)}."


def _with_room(place: str, view: KnowledgeView) -> str:
    """Return "the bed in the bedroom"; "the dining table" already says its room."""
    label, room = view.label(place), view.room_of(place)
    if room is None:
        return label
    first_word = view.label(room).removeprefix("the ").split()[0]
    return label if first_word in label.split() else f"{label} in {view.label(room)}"


def _contents(place: Phrase, view: KnowledgeView) -> str:
    here = place.sense.name
    spots = {here} if place.sense.is_entity else {e.id for e in view.of_type(here)}
    things = sorted(
        str(f.args[0])
        for f in (*view.snapshot.believed_facts(), *view.snapshot.assumed_facts())
        if f.pred is Pred.IS_PLACED and f.args[1] in spots
    )
    where = view.label(here) if place.sense.is_entity else f"the {here.replace('_', ' ')}"
    if not things:
        return f"I don't know of anything on {where} yet."
    return f"On {where} I know of {view.labels(things)}."


def _whereabouts(thing: Phrase, view: KnowledgeView, ids: list[str] | None = None) -> str:
    name = thing.sense.name
    if ids is None:
        ids = [name] if thing.sense.is_entity else [e.id for e in view.of_type(name)]
    seen = [f for i in ids for p in _WHEREABOUTS for f in view.believed(p, i)]
    told = [f for i in ids for p in _WHEREABOUTS for f in view.assumed(p, i)]
    if seen:
        return f"I saw that {_said(seen[0], view)}."
    if told:
        return f"I was told {_said(told[0], view)}; I haven't seen that myself."
    who = view.label(name) if thing.sense.is_entity else f"a {name.replace('_', ' ')}"
    return f"I don't know where {who} is; I can look if you like."


def _said(fact: Fact, view: KnowledgeView) -> str:
    return fact_words(fact, view.snapshot)
