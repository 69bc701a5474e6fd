"""Where a person or a thing is, said beside the command in the same breath: "Sarah is
in the kitchen, bring her a coke", "give Lisa a cup, she is in the guest bedroom", "my
friend Ben is on the sofa, could you give him a cup?", "there is a beer on the counter,
bring it to Mary".

The statement is read as person_places.py reads "to Peter in the dining room": a find
of that person at that place, before the frame that serves them. A name said first is
an antecedent for the command's pronoun ("bring *her* a coke"); a pronoun said in the
statement stands for the person the command named before it ("Lisa ..., *she* is").
A stranger said where to find is then someone to look for there, not "Who is Sarah?".
A thing said where is looked for there first: the place is its frame's source.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass, replace

from chatbot.nlu.clauses import lemma_of
from chatbot.nlu.coref import Discourse
from chatbot.nlu.frames import Reading
from chatbot.nlu.mentions import Mention, MentionKind, mention_at
from chatbot.nlu.parse import Parse, Sentence, Word
from chatbot.nlu.places import case_words
from chatbot.nlu.reported import is_report
from chatbot.nlu.slots import Problem, ProblemKind, SlotMentions
from chatbot.nlu.statement_words import RELATIONS
from kb.frames import Action, Frame
from kb.lexicon import Lexicon, verb_action

_WHERE_SOMEONE_IS = frozenset({"in", "at", "by", "near", "next to", "on", "beside", "in front of"})
_PERSON_PRONOUNS = frozenset({"he", "she", "they"})


@dataclass(frozen=True)
class SaidWhere:
    """ "<subject> is <case> <place>": the subject's mention and the place's name."""

    subject: Mention
    place: str
    at: tuple[int, int]
    """(sentence, word id) of the place's word: a frame given it as a source took the
    statement's place for where to get a thing ("give Lisa a cup, she is in the
    bedroom" does not say the cup is there)."""


def statements_of_place(parse: Parse, lexicon: Lexicon) -> tuple[SaidWhere, ...]:
    """Return each "<person> is in/on/at <place>" of the parse, and each thing someone
    says was left or put somewhere ("Mary left her book on my desk"), in the order said."""
    return tuple(
        found
        for index, sentence in enumerate(parse.sentences)
        for word in sentence.words
        if (found := _said_where(sentence, index, word, lexicon)
            or _said_left(sentence, index, word, lexicon)) is not None
    )


def _said_left(sentence: Sentence, index: int, verb: Word, lexicon: Lexicon) -> SaidWhere | None:
    """Return "<someone> left / put <a thing> on <place>" headed by ``verb``: where the
    thing is now, as "<the thing> is on <place>" says."""
    if not is_report(sentence, verb) or verb_action(lemma_of(verb)) is not Action.PUT:
        return None
    children = sentence.children(verb.id)
    things = [c for c in children if c.deprel == "obj"]
    places = [c for c in children
              if c.deprel.startswith("obl") and case_words(sentence, c) in _WHERE_SOMEONE_IS]
    if len(things) != 1 or len(places) != 1:
        return None
    thing = _thing(mention_at(sentence, things[0], lexicon, index))
    where = mention_at(sentence, places[0], lexicon, index)
    if thing is None or where.top not in ("room", "furniture") or where.name is None:
        return None
    doer = _subject(sentence, index, children, lexicon)
    owner = thing.owner
    if owner is not None and owner.kind is MentionKind.PRONOUN and doer is not None and (
        doer.kind is not MentionKind.PRONOUN
    ):
        thing = replace(thing, owner=doer)  # "Mary left *her* book": Mary's
    return SaidWhere(thing, where.name, (index, places[0].id))


def remember_subjects(said: tuple[SaidWhere, ...], discourse: Discourse) -> None:
    """Keep each named subject as an antecedent for the command's pronouns."""
    for statement in said:
        if statement.subject.kind is not MentionKind.PRONOUN:
            discourse.remember(statement.subject)


def remember_told(
    parse: Parse, lexicon: Lexicon, discourse: Discourse
) -> tuple[SlotMentions, ...]:
    """Keep each person and thing said of in a clause that is no command as an
    antecedent for the command's pronouns (the command's own mentions, bound later,
    come first): "Mary has been asking all morning, so take *her* three oranges", "The
    red book is for Alex. Bring *it* to *him*". Returns them, as words read."""
    people = _remember_each(parse, lexicon, discourse, _person_said_of,
                            lambda m: m.top == "human" and m.kind is MentionKind.ENTITY)
    things = _remember_each(parse, lexicon, discourse, _thing_said_of,
                            lambda m: m.top == "object" and m.kind is not MentionKind.PRONOUN)
    return (*people, *things)


def _remember_each(
    parse: Parse,
    lexicon: Lexicon,
    discourse: Discourse,
    said_of: Callable[[Sentence, Word], bool],
    kept: Callable[[Mention], bool],
) -> list[SlotMentions]:
    told: list[SlotMentions] = []
    for index, sentence in enumerate(parse.sentences):
        for word in sentence.words:
            if not said_of(sentence, word):
                continue
            mention = mention_at(sentence, word, lexicon, index)
            if kept(mention):
                discourse.remember(mention)
                told.append(SlotMentions(object=mention))
    return told


def _person_said_of(sentence: Sentence, word: Word) -> bool:
    """Return True for a name as the subject, or the predicate ("... is for Alex")."""
    return word.upos == "PROPN" and (word.deprel.startswith("nsubj") or any(
        c.deprel == "cop" for c in sentence.children(word.id)))


_TOLD_ROLES = ("nsubj", "nsubj:pass", "obj", "obl")


def _thing_said_of(sentence: Sentence, word: Word) -> bool:
    """Return True for a noun a clause that is no action is about ("the red book is for
    Alex", "asking for his cup")."""
    if word.deprel not in _TOLD_ROLES or word.upos != "NOUN" or word.head == 0:
        return False
    predicate = sentence.word(word.head)
    # the subject of anything but an action, also of a noun or name ("... is for Alex")
    said_of = ("VERB", "AUX", "ADJ", *(("NOUN", "PROPN") if "nsubj" in word.deprel else ()))
    return predicate.upos in said_of and not verb_action(lemma_of(predicate))


def with_people_said_where(reading: Reading, said: tuple[SaidWhere, ...]) -> Reading:
    """Return the reading with a find of each person at the place said of them, before
    the first frame that serves them (a find of them, or a move to them, becomes that
    find)."""
    reading = _with_things_said_where(reading, said)
    places: dict[int, tuple[Mention, str]] = {}  # frame number -> the person, the place
    for statement in said:
        if statement.subject.top == "object":
            continue
        person = _person_of(statement.subject, reading)
        if person is None or person.name is None:
            continue
        served = next(
            (i for i, (f, m) in enumerate(zip(reading.frames, reading.mentions, strict=False))
             if _serves(f, m, person.name, statement)),
            None,
        )
        if served is not None:
            places.setdefault(served, (person, statement.place))
    if not places:
        return reading
    frames: list[Frame] = []
    mentions: list[SlotMentions] = []
    moved: dict[int, int] = {}  # a frame's number before -> after the finds put in
    for index, (frame, slots) in enumerate(zip(reading.frames, reading.mentions, strict=False)):
        if index in places:
            person, place = places[index]
            find = Frame(Action.FIND, frame.actor, person.name, place, then=frame.then)
            if frame.action in (Action.FIND, Action.MOVE):
                frame, slots = find, SlotMentions(object=person)
            else:
                frames.append(find)
                mentions.append(SlotMentions(object=person))
                if _took_the_place(slots, said):
                    frame, slots = replace(frame, source=None), replace(slots, source=None)
                frame = replace(frame, then=False)
        moved[index] = len(frames)
        frames.append(frame)
        mentions.append(slots)
    problems = [
        p if p.frame is None else replace(p, frame=moved.get(p.frame, p.frame))
        for p in reading.problems
    ]
    named = {p.words.lower() for p in problems if p.kind is ProblemKind.UNKNOWN_NAME}
    for index, (person, _) in places.items():
        name = person.text.split()[-1]  # "my friend Ben": Ben
        if person.kind is MentionKind.UNKNOWN_NAME and name.lower() not in named:
            # a stranger named only in the statement: someone to look for there
            at = moved[index] if frames[moved[index]].action is Action.FIND else moved[index] - 1
            problems.append(Problem(ProblemKind.UNKNOWN_NAME, name, at, "object"))
    return replace(
        reading, frames=tuple(frames), mentions=tuple(mentions), problems=tuple(problems)
    )


def _said_where(sentence: Sentence, index: int, word: Word, lexicon: Lexicon) -> SaidWhere | None:
    """Return "<subject> is in <place>" headed by the place ``word``, or "there is <a
    thing> in <place>" headed by the thing ``word``; None for any other word."""
    children = sentence.children(word.id)
    if not any(c.deprel == "cop" and c.lemma.lower() == "be" for c in children):
        return None
    if case_words(sentence, word) in _WHERE_SOMEONE_IS:
        where = mention_at(sentence, word, lexicon, index)
        subject = _subject(sentence, index, children, lexicon)
    elif any(c.text.lower() == "there" for c in children):
        # "there is a beer on the counter", "is there a bowl in the dining room?"
        subject = _thing(mention_at(sentence, word, lexicon, index))
        word = next((c for c in children if case_words(sentence, c) in _WHERE_SOMEONE_IS), word)
        where = mention_at(sentence, word, lexicon, index)
    else:
        return None
    if where.top not in ("room", "furniture") or where.name is None or subject is None:
        return None
    return SaidWhere(subject, where.name, (index, word.id))


def _thing(mention: Mention) -> Mention | None:
    """Return the mention if it names a thing (a kind, or one the robot knows)."""
    kinds = (MentionKind.TYPE, MentionKind.ENTITY)
    if mention.top != "object" or mention.kind not in kinds:
        return None
    if mention.owner is not None and mention.owner.text.lower() == "there":
        return replace(mention, owner=None)  # "is there a bowl": read as "there's bowl"
    return mention


def subject_words(said: tuple[SaidWhere, ...]) -> tuple[str, ...]:
    """Return the words of the things the statements are about: said, and used (a
    command's pronoun stands for them), so no unread word."""
    return tuple(
        word.lower() for s in said if s.subject.top == "object" for word in s.subject.text.split()
    )


def _subject(
    sentence: Sentence, index: int, children: tuple[Word, ...], lexicon: Lexicon
) -> Mention | None:
    """Return the person the statement is about: a name ("my friend *Ben*"), or a
    personal pronoun (bound later)."""
    subjects = [c for c in children if c.deprel.startswith("nsubj")]
    said_with = [w for w in sentence.words if w.text.lower() in RELATIONS]  # "my friend Ben"
    for word in sorted(subjects, key=lambda w: w.upos != "PROPN"):
        if word.text.lower() in _PERSON_PRONOUNS:
            return Mention(MentionKind.PRONOUN, word.text, index, word.id)
        mention = mention_at(sentence, word, lexicon, index)
        if _thing(mention) is not None:
            return mention  # "the cup is in the kitchen, bring it to me"
        if mention.top == "human" and mention.kind in (
            MentionKind.ENTITY, MentionKind.UNKNOWN_NAME
        ):
            # "my friend Ben": the word for who they are to the speaker is theirs too
            kin = [w.text for w in said_with if abs(w.id - word.id) <= 2]
            return replace(mention, text=" ".join([*kin, mention.text])) if kin else mention
    return None


def _with_things_said_where(reading: Reading, said: tuple[SaidWhere, ...]) -> Reading:
    """Return the reading with the place said of a thing as where to look for it, in the
    first frame about that thing with no place of its own ("the cup is in the kitchen,
    bring it to me")."""
    frames = list(reading.frames)
    for statement in said:
        thing = statement.subject.name
        if statement.subject.top != "object" or thing is None:
            continue
        about = next(
            (i for i, f in enumerate(frames)
             if f.object == thing and f.source is None and f.action is not Action.PUT
             or f.object == thing and f.action is Action.FIND and f.source is None),
            None,
        )
        if about is not None:
            frames[about] = replace(frames[about], source=statement.place)
    if frames == list(reading.frames):
        return reading
    return replace(reading, frames=tuple(frames))


def _person_of(subject: Mention, reading: Reading) -> Mention | None:
    """Return the named person the statement is about: its own name, or for a pronoun
    the last person the command named before it."""
    if subject.kind is not MentionKind.PRONOUN:
        return subject
    before = [
        m for m in _people(reading)
        if (m.sentence, m.head) < (subject.sentence, subject.head) and m.name is not None
    ]
    return before[-1] if before else None


def _people(reading: Reading) -> Iterator[Mention]:
    for slots in reading.mentions:
        for mention in (slots.object, slots.goal):
            if mention is not None and mention.top == "human":
                yield mention


def _serves(frame: Frame, slots: SlotMentions, person: str, statement: SaidWhere) -> bool:
    """Return True for a frame that serves ``person`` with no place of its own said (or
    with the statement's place taken for one)."""
    unplaced = frame.source is None or _took_the_place(slots, (statement,))
    if frame.action in (Action.GIVE, Action.BRING, Action.MOVE):
        return frame.goal == person and unplaced
    return frame.action is Action.FIND and frame.object == person and unplaced


def _took_the_place(slots: SlotMentions, said: tuple[SaidWhere, ...]) -> bool:
    source = slots.source
    return source is not None and any((source.sentence, source.head) == s.at for s in said)
