"""The verbs of a statement of place: any verb between a subject and its place, and the
verbs of putting whose thing the fact is about.

"Mary is reading in the study", "the remote *fell* behind the sofa" (a verb no list
has), "Mary left her cup on the table", "I left my cup on the desk", "you'll find the
cups in the cupboard", "the oranges are kept in the fridge" (a placing verb before its
place is no placing: it is said of the subject).
"""

from __future__ import annotations

from chatbot.nlu.answers import Phrase
from chatbot.nlu.coref import Discourse
from chatbot.nlu.statement_phrases import only_trailing, place_at, subject_at
from chatbot.nlu.statement_words import (
    ADVERBS,
    COPULAS,
    PLACE_PREPOSITIONS,
    PLACING_VERBS,
    POSSESSIVES,
    SPEAKER_AUXILIARIES,
    SPEAKER_SUBJECTS,
    STATE_VERBS,
)
from chatbot.nlu.told import Told, Word, name_mention, remember_told, with_place
from kb.frames import SPEAKER
from kb.lexicon import Lexicon, Sense

MAX_VERB_WORDS = 5
"""More words than this between a subject and its place is no statement of place."""


def speaker_placed(
    words: list[Word], lexicon: Lexicon, scratch: Discourse, said: str
) -> list[Told] | None:
    """ "I left my cup on the desk", "we keep the beer in the cupboard", "you'll find the
    cups in the cupboard": the thing put is told about (the speaker is no subject here)."""
    subject = words[0].lower.split("'")[0] if words else ""  # "I", "we've", "you'll"
    if subject not in SPEAKER_SUBJECTS:
        return None
    index = 1
    while index < len(words) and words[index].lower in SPEAKER_AUXILIARIES:
        index += 1
    if index >= len(words) or words[index].lower not in PLACING_VERBS:
        return None
    if subject != "you" and words[index].lower in ("find", "see"):
        return None  # "I see the cup on the table" tells of no place put
    speaker = Told(Phrase(Sense(SPEAKER, "human", True), 0))
    placed = _left_thing(words, index + 1, speaker, lexicon, scratch, said)
    if placed:
        for fact in placed:
            remember_told(scratch, fact)
    return placed


def placed(
    words: list[Word], end: int, told: Told, lexicon: Lexicon, scratch: Discourse, said: str
) -> list[Told] | None:
    """ "is in the kitchen", "is reading in the study", "left her cup on the table"."""
    lowers = [w.lower for w in words]
    index, verbal = _past_relative(lowers, end), False
    while index < len(words) and lowers[index] not in PLACE_PREPOSITIONS:
        word = lowers[index]
        passive = index + 1 < len(words) and _is_preposition_at(lowers, index + 1)
        if word in PLACING_VERBS and not passive and (
            told.thing is not None or told.new_name is not None
        ):
            return _left_thing(words, index + 1, told, lexicon, scratch, said)
        if not _is_verbal(word, lexicon):
            return None
        verbal = verbal or word not in ADVERBS
        index += 1
        if index - end > MAX_VERB_WORDS:
            return None
    if not verbal or index >= len(words):
        return None
    place = place_at(words, index, lexicon)
    if place is None or not only_trailing(words, place[2], lexicon):
        return None
    return [with_place(told, place[0], place[1], place[3], said)]


def _left_thing(
    words: list[Word], start: int, told: Told, lexicon: Lexicon, scratch: Discourse, said: str
) -> list[Told] | None:
    """ "Mary left her cup on the dining table": the cup is told about, Mary owns it."""
    if told.thing is not None:
        remember_told(scratch, told)
    elif told.new_name is not None:
        scratch.remember(name_mention(told.new_name, told.gender))
    thing = subject_at(words, start, lexicon, scratch, named=True)  # "left a pen on ..."
    if thing is None or (thing[0].thing is None and thing[0].unknown is None) or (
        thing[0].thing is not None and thing[0].thing.sense.top != "object"
    ):
        return None
    after = thing[1]
    while after < len(words) and words[after].lower in ADVERBS:  # "put the book back on"
        after += 1
    place = place_at(words, after, lexicon)
    if place is None or not only_trailing(words, place[2], lexicon):
        return None
    return [with_place(thing[0], place[0], place[1], place[3], said)]


def _is_verbal(word: str, lexicon: Lexicon) -> bool:
    """Return True for a word that may stand between a subject and its place: any verb,
    known or not ("the remote *fell* behind the sofa"); a word that names a thing, an
    owner or an article starts another phrase, so the clause is no statement of place."""
    if word in COPULAS or word in ADVERBS or word in STATE_VERBS:
        return True
    if lexicon.sense(word) is not None or word in POSSESSIVES or word in _NOT_VERBS:
        return False
    return word.isalpha() and len(word) > 2


_NOT_VERBS = frozenset(
    {"the", "a", "an", "some", "this", "that", "these", "those", "me", "him", "her", "them",
     "us", "you", "it", "i", "we", "they", "he", "she", "and", "or", "but", "if", "of",
     "with", "from", "for", "about", "not", "no", "any", "every", "each", "what", "who"}
)


def _is_preposition_at(lowers: list[str], index: int) -> bool:
    return any(
        " ".join(lowers[index : index + len(p.split())]) == p for p in PLACE_PREPOSITIONS
    )


_RELATIVE_STARTS = frozenset({"you", "i", "we", "he", "she", "they", "that", "which", "who"})


def _past_relative(lowers: list[str], end: int) -> int:
    """Return where the subject's verb starts past a relative clause said of it ("the
    book *you want* is on the desk", "the cup *that Mary uses* is ..."), or ``end``."""
    if end + 1 >= len(lowers) or lowers[end] not in _RELATIVE_STARTS:
        return end
    if lowers[end + 1] in COPULAS:
        return end  # "the coke that is in the kitchen": the relative's verb is the copula
    for index in range(end + 2, min(end + 5, len(lowers))):
        if lowers[index] in PLACE_PREPOSITIONS:
            return end
        if lowers[index] in COPULAS:
            return index
    return end
