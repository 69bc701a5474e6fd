"""Where a command says a person is: "bring a coke to Peter *in the dining room*",
"go to the guest bedroom, find Lisa".

The place hung on the person names where to look for them. It used to be dropped
without a word (the robot then looked where it last saw them, or anywhere). Read as
the paper reads a told location, it becomes a find of that person at that place,
before the frame that serves them: "go to Anna in the bedroom" is a find of Anna in
the bedroom (finding someone is going to them), "bring Priya an apple at the dining
table" finds Priya at the dining table, then brings her the apple.
"""

from __future__ import annotations

from dataclasses import replace

from chatbot.nlu.frames import Reading
from chatbot.nlu.mentions import Mention, MentionKind, mention_at
from chatbot.nlu.parse import Parse, Sentence, Word
from chatbot.nlu.places import case_words, places_of
from chatbot.nlu.slots import SlotMentions
from kb.frames import Action, Frame
from kb.lexicon import Lexicon

_WHERE_SOMEONE_IS = frozenset({"in", "at", "by", "near", "next to", "on", "beside", "in front of"})


def with_people_located(reading: Reading, parse: Parse, lexicon: Lexicon) -> Reading:
    """Return the reading with a find of each served person at the place said on them."""
    frames: list[Frame] = []
    mentions: list[SlotMentions] = []
    went_to: str | None = None  # "go to the guest bedroom, find Lisa": look there
    moved: dict[int, int] = {}  # a frame's index before -> after the finds put in
    for index, (frame, said) in enumerate(zip(reading.frames, reading.mentions, strict=False)):
        if frame.action is Action.MOVE and said.goal is not None:
            went_to = said.goal.name if said.goal.top in ("room", "furniture") else None
        if _finds_someone(frame, said) and frame.source is None and went_to is not None:
            frame = replace(frame, source=went_to)
        person = _person_served(frame, said)
        place = _place_on(person, parse, lexicon) if person is not None else None
        if person is None or place is None or person.name is None or place == frame.source:
            moved[index] = len(frames)
            frames.append(frame)
            mentions.append(said)
            continue
        find = Frame(Action.FIND, frame.actor, person.name, place)
        if frame.action is Action.MOVE:
            # going to a person is finding them: one frame, not a find and a move
            moved[index] = len(frames)
            frames.append(find)
            mentions.append(SlotMentions(object=person))
            continue
        moved[index] = len(frames) + 1
        frames.extend((find, frame))
        mentions.extend((SlotMentions(object=person), said))
    if frames == list(reading.frames):
        return reading
    # what was found wrong with a frame stays with that frame (new_kinds.py reads them)
    problems = tuple(
        p if p.frame is None else replace(p, frame=moved.get(p.frame, p.frame))
        for p in reading.problems
    )
    return replace(reading, frames=tuple(frames), mentions=tuple(mentions), problems=problems)


def _finds_someone(frame: Frame, said: SlotMentions) -> bool:
    """Return True for a find of a person by name ("find Lisa")."""
    return (
        frame.action is Action.FIND
        and said.object is not None
        and said.object.top == "human"
        and said.object.kind in (MentionKind.ENTITY, MentionKind.UNKNOWN_NAME)
    )


def _person_served(frame: Frame, said: SlotMentions) -> Mention | None:
    """Return the mention of the person a give, bring or move goes to, if one: a
    person by name ("the woman on the sofa" is a description, read as one already)."""
    if frame.action not in (Action.GIVE, Action.BRING, Action.MOVE) or said.goal is None:
        return None
    named = said.goal.kind in (MentionKind.ENTITY, MentionKind.UNKNOWN_NAME)
    return said.goal if named and said.goal.top == "human" else None


def _place_on(person: Mention, parse: Parse, lexicon: Lexicon) -> str | None:
    """Return the room or furniture said on the person's noun ("Peter in the kitchen")."""
    if not 0 <= person.sentence < len(parse.sentences):
        return None
    sentence = parse.sentences[person.sentence]
    word = sentence.word(person.head)
    for argument in places_of(sentence, person.sentence, word, lexicon, set(), 0):
        place = argument.mention
        if argument.case in _WHERE_SOMEONE_IS and place.top in ("room", "furniture"):
            return place.name
    return _place_right_after(sentence, word, person.sentence, lexicon)


def _place_right_after(
    sentence: Sentence, person: Word, index: int, lexicon: Lexicon
) -> str | None:
    """Return the place of "to Peter *in the dining room*" hung on the verb instead of
    on the name (as the parser often does): the phrase must follow the name at once."""
    if person.head == 0:
        return None
    for sibling in sentence.children(person.head):
        if not sibling.deprel.startswith("obl") or sibling.id <= person.id:
            continue
        case = case_words(sentence, sibling)
        first = min([sibling.id, *(c.id for c in sentence.children(sibling.id))])
        if case not in _WHERE_SOMEONE_IS or first != person.id + 1:
            continue
        place = mention_at(sentence, sibling, lexicon, index)
        if place.top in ("room", "furniture"):
            return place.name
    return None
