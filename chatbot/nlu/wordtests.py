"""Word-level tests on a UD sentence: determiners, numbers, possessives, "of" phrases."""

from __future__ import annotations

from enum import StrEnum

from chatbot.nlu.parse import Sentence, Word
from kb.lexicon import colour_of, number_value, size_of

POSSESSIVE_SUFFIXES = ("'s", "\u2019s", "s'")


class Determiner(StrEnum):
    DEFINITE = "definite"
    INDEFINITE = "indefinite"
    ALL = "all"


DETERMINERS = {
    "the": Determiner.DEFINITE,
    "this": Determiner.DEFINITE,
    "that": Determiner.DEFINITE,
    "these": Determiner.DEFINITE,
    "those": Determiner.DEFINITE,
    "a": Determiner.INDEFINITE,
    "an": Determiner.INDEFINITE,
    "any": Determiner.INDEFINITE,
    "some": Determiner.INDEFINITE,
    "another": Determiner.INDEFINITE,
    "all": Determiner.ALL,
    "every": Determiner.ALL,
    "each": Determiner.ALL,
    "both": Determiner.ALL,
}
def of_complement(sentence: Sentence, word: Word) -> Word | None:
    for child in sentence.children(word.id):
        if child.deprel.startswith("nmod") and case_of(sentence, child) == "of":
            return child
    return None


def case_of(sentence: Sentence, word: Word) -> str | None:
    cases = [c.text.lower() for c in sentence.children(word.id) if c.deprel in ("case", "mark")]
    return " ".join(cases) if cases else None


ACCUSATIVES = frozenset({"me", "him", "us", "them"})


def is_misread_recipient(sentence: Sentence, word: Word) -> bool:
    """Return True for "me" in "bring me a coke" parsed as the possessive of "coke".

    An accusative pronoun is never a possessive, nor is "her" before a determiner
    ("give her the apple").
    """
    text = word.text.lower()
    if not word.deprel.startswith(("nmod:poss", "det")):
        return False
    if text in ACCUSATIVES:
        return True
    if text == "her" and word.id < len(sentence.words):
        following = sentence.word(word.id + 1)
        return following.upos in ("DET", "NUM") or following.text.lower() in ("a", "an", "the")
    return False


def is_attribute_word(word: Word) -> bool:
    text = word.text.lower()
    return text not in ("a", "an", "one") and is_attribute_text(text)


def is_attribute_text(text: str) -> bool:
    """Return True for a word said of a thing: a number, a colour or a size ("two",
    "red", "big"); ``text`` in lower case."""
    return (
        number_value([text]) is not None
        or colour_of(text) is not None
        or size_of(text) is not None
    )


def number_of(sentence: Sentence, head: Word) -> int | None:
    """Return the number a nummod child gives the head ("two hundred" included)."""
    for child in sentence.children(head.id):
        if not child.deprel.startswith("nummod"):
            continue
        parts = [c for c in sentence.children(child.id) if c.deprel != "punct"]
        words = sorted([child, *parts], key=lambda w: w.id)
        value = number_value(w.text for w in words)
        if value is None:
            value = number_value([child.text])
        if value is not None:
            return value
    if any(c.deprel.startswith("det") and c.text.lower() == "both"
           for c in sentence.children(head.id)):
        return 2  # "both books": two of them
    return None


def determiner_of(sentence: Sentence, head: Word) -> Determiner | None:
    for child in sentence.children(head.id):
        if child.deprel.startswith("det") and child.text.lower() in DETERMINERS:
            return DETERMINERS[child.text.lower()]
    return None


def has_no(sentence: Sentence, head: Word) -> bool:
    """Return True for "no cup", "not a pepsi" (of "a coke but not a pepsi")."""
    return any(
        (c.text.lower() in ("no", "none", "zero")
         and c.deprel.startswith(("det", "nummod", "advmod")))
        or (c.text.lower() in ("not", "never") and c.deprel.startswith("advmod"))
        for c in sentence.children(head.id)
    )


def is_possessive_token(word: Word) -> bool:
    """Return True for a name the tokenizer left with its clitic: "Mary's" as one token."""
    return word.text.endswith(POSSESSIVE_SUFFIXES) and len(word.text) > 2
