"""Word tests the clause reader asks of a sentence: is a verb negated, inside a
relative clause, part of a known phrase; does a noun follow; is a word a vocative."""

from __future__ import annotations

from chatbot.nlu.parse import Sentence, Word
from chatbot.nlu.repairs import NEGATIONS
from kb.lexicon import Lexicon


def negated_before(sentence: Sentence, verb: Word) -> bool:
    """Return True for "never give", "don't bring", "do not go" however they were hung."""
    before = [sentence.word(i).text.lower() for i in range(max(1, verb.id - 2), verb.id)]
    return bool(before) and (before[-1] in NEGATIONS or before[-2:] == ["do", "not"])


def noun_after(sentence: Sentence, word: Word) -> bool:
    """Return True when a noun follows ``word`` before the phrase ends ("one apple")."""
    for following in sentence.words[word.id :]:
        if following.upos in ("NOUN", "PROPN"):
            return True
        if following.upos not in ("ADJ", "DET", "NUM", "ADV"):
            return False
    return False


def and_after(sentence: Sentence, word: Word, verb: Word) -> bool:
    """Return True for a word after the verb that an "and" joins on: no vocative."""
    return word.id > verb.id and any(
        c.deprel == "cc" and c.text.lower() == "and" for c in sentence.children(word.id)
    )


def is_vocative(word: Word, verb: Word) -> bool:
    """Return True for "Robot, ..." hung on the verb as obj/dep/nsubj."""
    return word.text.lower() in ("robot", "you") and word.id < verb.id


def has_core_child(sentence: Sentence, word: Word) -> bool:
    return any(
        c.deprel.split(":")[0] in ("obj", "iobj", "obl", "compound", "advmod", "xcomp")
        for c in sentence.children(word.id)
    )


def starts_known_phrase(sentence: Sentence, word: Word, lexicon: Lexicon) -> bool:
    if word.id >= len(sentence.words):
        return False
    following = sentence.word(word.id + 1)
    sense = lexicon.sense(f"{word.text} {following.text}")
    return sense is not None


def inside_relative(sentence: Sentence, word: Word) -> bool:
    """Return True for the verb of a relative clause ("that I left", "which is").

    An infinitive ("you *to bring* me the remote" read as acl) is not one.
    """
    infinitive = any(
        c.text.lower() == "to" and c.deprel == "mark" for c in sentence.children(word.id)
    )
    return (word.deprel.startswith("acl") and not infinitive) or any(
        c.text.lower() in ("that", "which", "who", "where")
        and c.deprel.split(":")[0] in ("nsubj", "obj", "mark", "advmod")
        and c.id < word.id
        for c in sentence.children(word.id)
    )
