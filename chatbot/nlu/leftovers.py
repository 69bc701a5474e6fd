"""Words of a command that no frame uses: named back, never dropped in silence.

Two kinds: text that is code, not English ("put the cup on the desk :- not in(cup,
desk).", "{"x": 1}", "; DROP TABLE kb;--"), cut off before parsing so the parser
cannot read places or things into it; and unknown words the reading used for nothing
("bring me a coke blorp zzz"). The robot says "I didn't understand '...'" about both.
"""

from __future__ import annotations

import re

from chatbot.nlu.descriptions import WRAPPERS, person_descriptions
from chatbot.nlu.mentions import PRONOUNS, ROBOT_WORDS, SPEAKER_WORDS, Mention
from chatbot.nlu.parse import Parse, Sentence, Word
from chatbot.nlu.places import RELATIONAL_NOUNS
from chatbot.nlu.repairs import NEGATIONS, PARTICLES
from chatbot.nlu.sequence import ORDER_FILLERS
from chatbot.nlu.slots import SlotMentions
from chatbot.nlu.spelling import MIN_LENGTH, slips_between
from chatbot.nlu.statement_words import RELATIONS
from chatbot.nlu.wordtests import DETERMINERS
from kb.lexicon import Lexicon, colour_of, number_value, size_of, verb_action
from kb.lexicon_words import (
    CONTAINER_WORDS,
    COURTESY_WORDS,
    NEED_WORDS,
    PURPOSE_WORDS,
    QUANTITY_WORDS,
    STAY_VERBS,
    UNNAMED_THINGS,
)

# brackets are left out: "[31m" is what a terminal's colour codes leave once cleaned
_CODE = re.compile(r"[(){}<>=#|\\^~$*+@`]|:-|--|::|&&")
_EMOTICONS = frozenset({":)", ":(", ":-)", ":-(", ";)", ";-)", ":D", ":-D", "<3", ":P", ":p"})
# Open-class words a command may carry that name nothing the robot must act on.
_HARMLESS = frozenset(
    {"please", "pls", "plz", "thanks", "thank", "thx", "ty", "ok", "okay", "hey", "hi",
     "hello", "sir", "madam", "buddy", "mate", "dear", "favor", "favour", "thing", "things",
     "something", "anything", "stuff", "time", "moment", "minute", "sec", "second", "way",
     "today", "tonight", "morning", "evening", "asap", "yes", "yeah", "sure", "cheers",
     "kindly", "lot", "bit", "hurry", "quick", "fast", "straight", "each", "too",
     # when, said around a task that is done now anyway
     "anymore", "again", "later", "soon", "now", "instead", "tomorrow"}
)
_FURNITURE_PARTS = frozenset(
    {"top", "bottom", "middle", "upper", "lower", "left", "right", "front", "back"}
)
_CANDIDATE_UPOS = frozenset({"NOUN", "PROPN", "X", "SYM", "ADJ", "INTJ", "NUM"})


def split_code(text: str) -> tuple[str, str]:
    """Return (the English part, the code part) of a command: code runs to the end.

    A ";" counts as code only in a text with other code in it ("kb;--"), since people
    also write "go to the kitchen; then ...".
    """
    tokens = list(re.finditer(r"\S+", text))
    coded = [t for t in tokens if t.group() not in _EMOTICONS and _CODE.search(t.group())]
    if not coded:
        return text, ""
    start = coded[0].start() + _CODE.search(coded[0].group()).start()  # type: ignore[union-attr]
    semicolon = text.find(";")
    if 0 <= semicolon < start:
        start = semicolon
    return text[:start].rstrip(), text[start:].strip()


def unread_words(
    parse: Parse, mentions: tuple[SlotMentions, ...], lexicon: Lexicon, said: tuple[str, ...]
) -> tuple[str, ...]:
    """Return the unknown words the frames do not use, in runs as typed ("blorp zzz").

    ``said``: words already named back another way (qualities the robot cannot judge).
    """
    used = _used_words(parse, [m for slots in mentions for m in _mentions_of(slots)])
    counts = {m.number for slots in mentions for m in _mentions_of(slots)}
    runs: list[list[str]] = []
    framed = {m.sentence for slots in mentions for m in _mentions_of(slots)}
    # "give James one" with nothing said before: the question asks what "one" is
    asked = any(slots.object is None for slots in mentions)
    for index, sentence in enumerate(parse.sentences):
        last = -1
        first_run = len(runs)
        described = person_descriptions(sentence, lexicon).words  # "raising their right arm"
        for word in sentence.words:
            text = word.text.lower()
            of_after = word.id < len(sentence.words) and sentence.word(word.id + 1).text == "of"
            unread = _unread(word.text, word.upos, word.lemma, lexicon, of_after) or _stray_count(
                text, word.upos, counts
            )
            if not unread or (index, word.id) in used or (asked and text in ("one", "ones")):
                continue
            if word.id in described or _read_in_a_compound(sentence, word, lexicon):
                continue
            if text in said or _in_known_phrase(sentence.words, word.id, lexicon):
                continue
            if runs and last == word.id - 1:
                runs[-1].append(word.text)
            else:
                runs.append([word.text])
            last = word.id
        if len(runs) > first_run and index not in framed:
            # a sentence no frame came from ("... . actually no apple"): all of it
            runs[first_run:] = [[w.text for w in sentence.words if w.upos != "PUNCT"]]
    return tuple(" ".join(run) for run in runs)


def _used_words(parse: Parse, mentions: list[Mention]) -> set[tuple[int, int]]:
    """Return (sentence, word id) of the words of each mention's phrase, near its head
    ("living room"; not "glorp" of "a beer glorp" that the parser made the head), and
    not the same word said elsewhere."""
    used: set[tuple[int, int]] = set()
    for mention in mentions:
        if not 0 <= mention.sentence < len(parse.sentences):
            continue
        words = parse.sentences[mention.sentence].words
        said = mention.text.lower().split()
        near = range(max(1, mention.head - len(said) - 2), mention.head + len(said) + 3)
        used.update(
            (mention.sentence, i)
            for i in near
            if i <= len(words) and words[i - 1].text.lower() in said
        )
    return used


def _stray_count(text: str, upos: str, counts: set[int | None]) -> bool:
    """Return True for a number that counts none of the frames' things ("a coke 3")."""
    value = number_value([text]) if upos == "NUM" else None
    return value is not None and value not in counts


def _mentions_of(slots: SlotMentions) -> list[Mention]:
    found = [m for m in (slots.object, slots.source, slots.goal) if m is not None]
    return found + [m.owner for m in found if m.owner is not None]


def _unread(text: str, upos: str, lemma: str, lexicon: Lexicon, of_after: bool) -> bool:
    """Return True for a word no frame may use unnoticed; ``of_after``: "of" follows it."""
    lower = text.lower()
    if upos not in _CANDIDATE_UPOS or not any(ch.isalnum() for ch in lower):
        return False
    # "on top of", "a bottle of water": words the mentions read through
    through = of_after and (
        lemma.lower() in RELATIONAL_NOUNS or lemma.lower() in CONTAINER_WORDS
        or lemma.lower() in QUANTITY_WORDS or lower in CONTAINER_WORDS
    )
    sense = lexicon.sense(text)
    if lower in UNNAMED_THINGS:
        return False  # "bring me a thing": the question asks what it is
    if sense is not None and upos in ("NOUN", "PROPN") and sense.top == "object":
        # a thing said but in no frame ("a coke the beer"); places and people said
        # around a frame narrow it ("the table in the kitchen", "Alex in the bedroom")
        return not through
    known = (
        sense is not None
        or verb_action(lower) is not None
        or verb_action(lemma.lower()) is not None
        # "go and stand by the fridge" with "stand" tagged a noun: where to be, said
        or lower in STAY_VERBS or lemma.lower() in STAY_VERBS
        or colour_of(lower) is not None
        or size_of(lower) is not None
        or number_value([lower]) is not None
    )
    closed = lower in SPEAKER_WORDS | ROBOT_WORDS | PRONOUNS | WRAPPERS | NEGATIONS | PARTICLES
    closed = closed or through
    said_around = lower in _HARMLESS | ORDER_FILLERS or lower in COURTESY_WORDS
    said_around = said_around or lower in NEED_WORDS
    said_around = said_around or _courtesy_slip(lower)
    return not (known or closed or lower in DETERMINERS or said_around)


def _read_in_a_compound(sentence: Sentence, word: Word, lexicon: Lexicon) -> bool:
    """Return True for a word the thing's name reads through: "xbox" of "the xbox
    controller" (an English compound is a kind of its head, a thing we know), and
    "bottle" of "the water bottle" (a container named after what is in it)."""
    if not word.text.isalpha():
        return False
    lower = word.text.lower()
    if word.id > 1 and (lower in CONTAINER_WORDS or word.lemma.lower() in CONTAINER_WORDS):
        before = lexicon.sense(sentence.word(word.id - 1).text)
        if before is not None and not before.is_entity and before.top == "object":
            return True
    if lower in PURPOSE_WORDS and _purpose_of(sentence, word):
        return True
    if lower in RELATIONS and word.id < len(sentence.words):
        # "my cousin Peter": who Peter is to the speaker, said of the person served
        named = sentence.word(word.id + 1)
        if named.upos == "PROPN" or named.text[:1].isupper():
            return True
    if lower in _FURNITURE_PARTS and word.id < len(sentence.words):
        # "the top shelf", "the left drawer": a part of the furniture, which the robot
        # reaches by going to the furniture
        after = lexicon.sense(sentence.word(word.id + 1).text)
        if after is not None and after.top == "furniture":
            return True
    if word.deprel != "compound" or word.upos not in ("NOUN", "PROPN", "X"):
        return False
    if word.head != word.id + 1 or lexicon.sense(lower) is not None:
        return False
    head = lexicon.sense(sentence.word(word.head).text)
    return head is not None and not head.is_entity and head.top == "object"


def _purpose_of(sentence: Sentence, word: Word) -> bool:
    """Return True for "movie" of "chips for the movie": what a thing is for, which
    changes nothing the robot does."""
    if not any(c.deprel == "case" and c.text.lower() == "for" for c in sentence.children(word.id)):
        return False
    return word.deprel.startswith("nmod") or word.deprel.startswith("obl")


def _courtesy_slip(word: str) -> bool:
    """Return True for "plese", "thnaks": a slip in a word that asks for nothing."""
    return len(word) >= MIN_LENGTH and any(
        slips_between(word, courtesy, 1) <= 1 for courtesy in COURTESY_WORDS
    )


def _in_known_phrase(words: tuple[Word, ...], word_id: int, lexicon: Lexicon) -> bool:
    """Return True for "living" of "living room": a word of a phrase the lexicon knows."""
    texts = [w.text for w in words]
    i = word_id - 1
    pairs = []
    if i > 0:
        pairs.append(f"{texts[i - 1]} {texts[i]}")
    if i + 1 < len(texts):
        pairs.append(f"{texts[i]} {texts[i + 1]}")
    alone = lexicon.sense(texts[i])
    # "the bowl" names what "bowl" names: no phrase of its own
    return any(lexicon.sense(pair) not in (None, alone) for pair in pairs)
