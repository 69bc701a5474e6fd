"""Words of a sentence that say something of someone rather than ask the robot to act:
a verb that reports what someone did ("Mary *left* her book on my desk"), and a word
for who a person is to the speaker ("my *friend* Ben").
"""

from __future__ import annotations

from chatbot.nlu.parse import Sentence, Word
from chatbot.nlu.statement_words import RELATIONS


def is_report(sentence: Sentence, verb: Word) -> bool:
    """Return True for a verb that tells what someone did: finite, in the past, with a
    subject of its own ("Mary *left* her book on my desk", "I *put* my keys somewhere").
    A command has no subject and is never in the past."""
    feats = verb.feats.split("|")
    past = "Tense=Past" in feats and "VerbForm=Fin" in feats
    return past and any(c.deprel.startswith("nsubj") for c in sentence.children(verb.id))


def names_who_follows(sentence: Sentence, word: Word) -> bool:
    """Return True for "friend" of "my friend Ben" hung beside the name: who the
    person named next is to the speaker."""
    if word.text.lower() not in RELATIONS or word.id >= len(sentence.words):
        return False
    after = sentence.word(word.id + 1)
    return after.upos == "PROPN" and after.head in (word.id, word.head)
