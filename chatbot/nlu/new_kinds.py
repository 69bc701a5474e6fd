"""Things of a kind the robot has no word for: "bring me a pen" in a house of cokes.

The house the robot knows is not all there is (the paper's open world): a noun a
person asks for as the thing to fetch, put or find names a kind of thing, which the
robot then looks for like any thing it has not seen. Only a plain noun in the object
slot is read so ("the pen"); a word in a place or person slot, several unknown words
in one phrase, or a word a slip away from a known one (spelling.py, tried first) stay
unknown and are named back.
"""

from __future__ import annotations

import re

from asp.run.report import indefinite_article
from chatbot.nlu.frames import Reading
from chatbot.nlu.parse import Parse
from chatbot.nlu.slots import ProblemKind
from chatbot.nlu.spelling import slips_between
from chatbot.nlu.wordtests import is_attribute_text
from kb.lexicon import Lexicon
from kb.lexicon_words import NOT_THINGS

_KIND_WORD = re.compile(r"[a-z]{3,24}")
_OWNERS = frozenset({"my", "your", "his", "her", "their", "our"})


def new_kinds(reading: Reading, parse: Parse, lexicon: Lexicon) -> tuple[str, ...]:
    """Return the kinds the reading's unknown words name, or () if any is not one."""
    unknown = [p for p in reading.problems if p.kind is ProblemKind.UNKNOWN_WORD]
    if not unknown:
        return ()
    kinds: list[str] = []
    for problem in unknown:
        kind = _kind_of(problem.frame, problem.slot, reading, parse, lexicon)
        if kind is None:
            return ()
        kinds.append(kind)
    return tuple(dict.fromkeys(kinds))


def _kind_of(
    frame: int | None, slot: str | None, reading: Reading, parse: Parse, lexicon: Lexicon
) -> str | None:
    if slot != "object" or frame is None or not 0 <= frame < len(reading.mentions):
        return None
    mention = reading.mentions[frame].object
    if mention is None or not 0 <= mention.sentence < len(parse.sentences):
        return None
    sentence = parse.sentences[mention.sentence]
    word = sentence.word(mention.head)
    said = mention.text.lower().split()
    head = word.text.lower()
    # "my phone charger": a kind named by its head noun, with whose it is and the noun
    # before it that says what it is for
    compounds = {c.text.lower() for c in sentence.children(word.id)
                 if c.deprel == "compound" and c.upos in ("NOUN", "PROPN")}
    if head not in said or not all(
        is_attribute_text(w) or w in compounds or w in _OWNERS for w in said if w != head
    ):
        return None  # one unknown noun, with a number, colour or size at most ("two towels")
    lemma = _kind_word(word.text.lower(), (word.lemma or word.text).lower())
    if lexicon.sense(lemma) is not None and lexicon.sense(head) is None and head != lemma:
        lemma = head  # "glasses" is no plural of the "glass" the robot knows as a cup
    if word.upos != "NOUN" or not _KIND_WORD.fullmatch(lemma) or lexicon.sense(lemma):
        return None
    if lemma in NOT_THINGS:
        return None  # "bring me a break": no thing to look for
    return lemma


def _kind_word(text: str, lemma: str) -> str:
    """Return the lemma where the typed word is it or a regular plural of it, else the
    word as typed: the lemmatizer, never shown the word, may cut it ("charger" as
    "charge"), and a kind the typed word is not a form of would not name it."""
    plurals = {lemma, lemma + "s", lemma + "es", lemma[:-1] + "ies" if lemma.endswith("y") else ""}
    return lemma if text in plurals else text


def slip_of_a_kind(word: str, lexicon: Lexicon) -> str | None:
    """Return the one kind of thing ``word`` is a slip away from ("ber": beer), if one.

    Short words are left to spelling.py's rule elsewhere ("cap" could be cup or can);
    where a thing to fetch is meant, only kinds of things compete, so one slip from
    exactly one of them is that one."""
    near = {
        name
        for phrase, name in lexicon.type_words.items()
        if phrase.isalpha()
        and lexicon.types.top(name) == "object"
        and slips_between(word, phrase, 1) <= 1
    }
    return near.pop() if len(near) == 1 else None


def new_kinds_text(kinds: tuple[str, ...]) -> str:
    """Return what the robot says of kinds it has just learnt (none: "")."""
    if not kinds:
        return ""
    words = [kind.replace("_", " ") for kind in kinds]
    named = " or ".join(f"{indefinite_article(word)} {word}" for word in words)
    return f"I haven't heard of {named} before; I'll look for one like any other thing."
