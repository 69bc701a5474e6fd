"""Checks and helpers of the dialogue: vague referents, unknown places, answers to match."""

from __future__ import annotations

from collections.abc import Sequence

from chatbot.nlu import answers
from chatbot.nlu.rewrite import fill_slot
from chatbot.nlu.understand import Clarify
from kb.facts import Pred
from kb.frames import Action, Attr, Frame, Modifier
from kb.lexicon import Lexicon, verb_action
from kb.snapshot import KnowledgeSnapshot


def vague_referent(
    frames: Sequence[Frame], snapshot: KnowledgeSnapshot
) -> tuple[int, str, str, tuple[str, ...]] | None:
    """Return (frame, slot, kind, entity ids) for a place or person named only by its kind."""
    for index, frame in enumerate(frames):
        for slot in ("source", "goal", "object"):
            name = getattr(frame, slot)
            if name is None or name in snapshot.entities or name not in snapshot.types:
                continue
            if snapshot.types.top(name) not in ("room", "furniture", "human"):
                continue
            if slot == "object" and frame.action not in (Action.FIND, Action.MOVE):
                continue
            # in the order the world lists them, which is how people think of the house
            options = tuple(e for e in snapshot.entities if snapshot.is_a(e, name))
            return index, slot, name, options
    return None


def unknown_whereabouts(
    frames: Sequence[Frame], snapshot: KnowledgeSnapshot
) -> tuple[int, str] | None:
    """Return (frame, kind) of a thing to fetch that the robot knows nowhere, if any."""
    seen: set[str] = set()
    for index, frame in enumerate(frames):
        thing = frame.object
        if thing is None or thing in seen:
            continue
        seen.add(thing)
        if frame.action not in (Action.GET, Action.BRING, Action.GIVE, Action.FIND):
            continue
        if frame.source is not None or thing in snapshot.entities or thing not in snapshot.types:
            continue
        if snapshot.types.top(thing) == "object" and not snapshot.of_type(thing):
            return index, thing
    return None


def source_for_all(frames: Sequence[Frame], thing: str, place: str) -> tuple[Frame, ...]:
    """Return the frames with ``place`` as the source of the first frame about ``thing``."""
    for index, frame in enumerate(frames):
        if frame.object == thing and frame.action is not Action.PUT:
            return (
                fill_slot(frames, index, "source", place) if frame.source is None else tuple(frames)
            )
    return tuple(frames)


def pick(
    text: str,
    choices: Sequence[str],
    lexicon: Lexicon,
    last: tuple[str, tuple[str, ...]] | None,
) -> str | None:
    """Return the choice an answer names: by name, by a distinctive word, or by order."""
    for phrase in answers.known_phrases(text, lexicon):
        if phrase.sense.name in choices:
            return phrase.sense.name
    words = set(answers.words_of(text))
    hits = [c for c in choices if words & (set(c.split("_")) - shared_words(choices))]
    if len(hits) == 1:
        return hits[0]
    for word, position in _ORDINALS.items():
        if word in words and -len(choices) <= position < len(choices):
            return choices[position]
    return None


_ORDINALS = {
    "first": 0,
    "second": 1,
    "third": 2,
    "fourth": 3,
    "last": -1,
    "latter": -1,
    "former": 0,
}


def shared_words(choices: Sequence[str]) -> set[str]:
    parts = [set(c.split("_")) for c in choices]
    return set.intersection(*parts) if parts else set()


def phrase_modifiers(name: str, phrase: answers.Phrase) -> list[Modifier]:
    out = []
    if phrase.colour:
        out.append(Modifier(Attr.COLOUR, name, phrase.colour))
    if phrase.size:
        out.append(Modifier(Attr.SIZE, name, phrase.size))
    if phrase.number and phrase.number > 1:
        out.append(Modifier(Attr.NUMBER, name, phrase.number))
    return out


def is_name(question: Clarify) -> bool:
    """Return True for "Who is Lisa?" (an unknown name), not "Who do you mean by 'her'?"."""
    return question.question.startswith("Who is ")


def looks_like_command(text: str, lexicon: Lexicon) -> bool:
    """Return True if a reply starts with an action verb: a new command, not an answer."""
    words = [w for w in answers.words_of(text) if w not in ("please", "robot", "now", "then")]
    return bool(words) and verb_action(words[0]) is not None


def reworded(question: Clarify) -> Clarify:
    prefix = "Sorry, I didn't get that. "
    text = question.question.removeprefix(prefix)
    return Clarify(
        prefix + text,
        question.kind,
        question.about,
        question.candidates,
        question.frame,
        question.slot,
    )


def sentence(message: str) -> str:
    """Return a message as a sentence: capital first letter, final full stop."""
    text = message.strip()
    if not text:
        return "I can't do that."
    text = text[0].upper() + text[1:]
    return text if text.endswith((".", "?", "!")) else text + "."


def person_nowhere(frames: Sequence[Frame], snapshot: KnowledgeSnapshot) -> tuple[int, str] | None:
    """Return (frame, person id) of a person to meet whose whereabouts the KB lacks."""
    facts = (*snapshot.believed_facts(), *snapshot.assumed_facts())
    placed = {
        str(f.args[0]) for f in facts if f.pred in (Pred.IN_ROOM, Pred.IS_NEAR) and f.args
    }
    for index, frame in enumerate(frames):
        for name in (frame.goal, frame.object if frame.action is Action.FIND else None):
            if name is None or name == snapshot.speaker or name not in snapshot.entities:
                continue
            if snapshot.is_a(name, "human") and name not in placed:
                return index, name
    return None
