"""The grammar of a clause, by its shape: a subject and a finite verb (a statement, or
a command said as one: "you could bring me a coke"), an imperative, an "if you could"
request, a clause with no subject ("sounds good"), a word said for itself ("lol").

Read on the words ``remarks.words_of`` gives, lead-ins off (chatbot/dialogue_acts/remarks.py).
"""

from __future__ import annotations

from chatbot.dialogue_acts.remark_words import (
    AUXILIARIES,
    BASE_FORMS,
    DETERMINERS,
    INTERJECTIONS,
    IRREGULAR_PAST,
    MID_ADVERBS,
    OBJECT_STARTS,
    PREPOSITIONS,
    SUBJECT_PRONOUNS,
)
from chatbot.nlu.answers import longest_at
from kb.lexicon import Lexicon, verb_action

SOFT = frozenset({"please", "pls", "possibly", "just", "kindly", "maybe", "not", "also",
                   "quickly", "now", "go", "and"})
"""Words inside a request that change nothing of it ("could you *just* bring ...")."""


_NO_VERBS = frozenset({"together", "instead", "first", "later", "here", "there", "again",
                       "back", "too", "also", "please", "now", "then", "both", "each",
                       "either", "today", "tonight", "tomorrow", "anyway", "though"})
"""Words after a thing that say how or when, never its verb ("the blue book together")."""


def subject_and_verb(words: list[str], lexicon: Lexicon) -> bool:
    """Return True where a subject is followed by a finite verb: a statement."""
    end = subject_end(words, lexicon)
    if end is None or end >= len(words):
        return False
    while end < len(words) - 1 and words[end] in MID_ADVERBS:
        end += 1
    if words[end] in ("you", "i", "we", "he", "she", "they", "that", "which") and any(
        w in AUXILIARIES for w in words[end + 2:end + 5]
    ):
        return True  # "the book you want is on the desk": a relative clause, then its verb
    verb = words[end]
    if verb in AUXILIARIES or verb in IRREGULAR_PAST or inflected(verb):
        return True
    # after a pronoun or a known noun, the next word that names nothing is its verb
    # ("they live in the cupboard", "I love you"); "one to me" has none
    closed = DETERMINERS | PREPOSITIONS | OBJECT_STARTS | SUBJECT_PRONOUNS | _NO_VERBS
    return (
        verb.isalpha() and len(verb) > 1 and verb not in closed
        and longest_at(words, end, lexicon) is None
    )


def subject_end(words: list[str], lexicon: Lexicon) -> int | None:
    first = words[0]
    if first in SUBJECT_PRONOUNS:
        return 1
    index = 0
    while index < len(words) and words[index] in DETERMINERS:
        index += 1
    noun = index
    for _ in range(5):  # a noun phrase of a few words: "the blue bowl", "Mary 's sister"
        if index >= len(words):
            return None
        match = longest_at(words, index, lexicon)
        if match is None:
            word = words[index]
            if word in AUXILIARIES or word in IRREGULAR_PAST:
                return index if index > 0 else None
            if index > noun and inflected(word):  # "the vase toppled": its verb
                return index
            index += 1
            continue
        index += match[0]
        if words[index:index + 1] == ["'s"]:
            if longest_at(words, index + 1, lexicon) is None:
                return index  # "Mary's gone to bed": the 's is "is"
            index += 1  # "Mary's book"
            continue
        if longest_at(words, index, lexicon) is None:  # "the kitchen door": one noun
            return index
    return None


def asks_you_to(words: list[str]) -> bool:
    """Return True where the robot is asked to do a thing it can inside a clause ("...
    if you could bring me an apple", "I wonder whether you can find Mary")."""
    for index, word in enumerate(words[:-2]):
        if word in ("you", "u") and words[index + 1] in YOU_MODALS:
            verb = next((w for w in words[index + 2:] if w not in SOFT), "")
            if verb_action(verb) is not None:
                return True
    return False


YOU_MODALS = frozenset({"can", "could", "would", "will", "'ll", "might", "should", "must"})


def imperative(words: list[str], lexicon: Lexicon) -> bool:
    """ "switch off the lights", "tell me a joke": a verb the robot has no skill for,
    told to it (a word no list knows, before what starts its object)."""
    first = words[0]
    if len(words) < 2 or not first.isalpha():
        return False
    named = longest_at(words, 1, lexicon)  # "make James's a coke", "wake Alex up"
    if words[1] not in OBJECT_STARTS and (
        named is None or named[1].top != "human" or not named[1].is_entity
    ):
        return False
    if first in INTERJECTIONS or first in DETERMINERS or first in AUXILIARIES:
        return False
    if first in PREPOSITIONS or first in IRREGULAR_PAST - BASE_FORMS:
        return False
    return not inflected(first) and lexicon.sense(first) is None


def subjectless(first: str, lexicon: Lexicon) -> bool:
    """ "makes sense", "changed my mind", "got it", "testing": a verb whose subject
    (the speaker, "that") is left out tells, it asks nothing."""
    if lexicon.sense(first) is not None or verb_action(first) is not None:
        return False
    return first in IRREGULAR_PAST or inflected(first) or first.endswith("ing")


def said_for_itself(word: str) -> bool:
    """Return True for an interjection, or a manner adverb said of the task ("quietly")."""
    return word in INTERJECTIONS or (word.endswith("ly") and len(word) > 4)


def inflected(word: str) -> bool:
    """Return True for a verb form with a tense ending ("fell" aside): -s, -ed."""
    if not word.isalpha() or len(word) < 4:
        return False
    return word.endswith("ed") or (word.endswith("s") and not word.endswith(("ss", "us", "is")))
