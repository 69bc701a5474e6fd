"""Mending what a parser gets wrong before the clause rules read a sentence.

Each repair is safe on a right tree and fixes one kind of mistake seen from parsers
trained on little data: a second verb tagged as a noun and hung on the first, numbers
and names tagged as verbs, "up" of "pick up" read as a preposition, "of water" hung on
the verb.
"""

from __future__ import annotations

from dataclasses import replace

from chatbot.nlu.mentions import PRONOUNS, SPEAKER_WORDS, Mention
from chatbot.nlu.parse import Sentence, Word
from chatbot.nlu.places import Argument
from kb.lexicon import Lexicon, colour_of, number_value, size_of
from kb.lexicon_words import CONTAINER_WORDS, QUANTITY_WORDS

NEGATIONS = frozenset({"not", "n't", "never", "dont", "don't", "nt"})


_CLAUSE_STARTERS = frozenset({"and", ",", "then", "to", "please", "you", ";", "also", "robot"})


def starts_clause(sentence: Sentence, word: Word) -> bool:
    if word.upos in ("DET", "ADP", "PRON", "NUM", "PUNCT", "CCONJ", "AUX", "PART"):
        return False
    if word.id == 1:
        return True
    return sentence.word(word.id - 1).text.lower() in _CLAUSE_STARTERS


_FUNCTION_WORDS = frozenset(
    {"some", "all", "any", "both", "every", "each", "up", "down", "over", "out", "away",
     "back", "here", "there", "please", "kindly", "then", "now", "also", "just", "one",
     "something", "anything"}
)


def is_misread_word(word: Word, lexicon: Lexicon) -> bool:
    """Return True for a word that is no verb whatever its tag: a name, a number, "some"."""
    text = word.text.lower()
    return (
        lexicon.sense(text) is not None
        or number_value([text]) is not None
        or colour_of(text) is not None
        or size_of(text) is not None
        or text in _FUNCTION_WORDS
        or text in SPEAKER_WORDS
        or text in NEGATIONS
        or text in PRONOUNS
        or text.endswith("ly")
        or not text.isalpha()
        or (word.id > 1 and word.text[:1].isupper())
    )


def dependents_by_verb(sentence: Sentence, verbs: list[Word]) -> dict[int, tuple[Word, ...]]:
    """Return each clause verb's dependents, a dependent going to the closest verb before it.

    In an imperative the arguments follow their verb, so this changes nothing in a right
    tree and mends a flat one ("go to the kitchen and bring me a coke" with "me" and
    "coke" hung on "go"). Dependents before every verb stay with their own head.
    """
    verb_ids = {v.id for v in verbs}
    owned: dict[int, list[Word]] = {v.id: [] for v in verbs}
    for verb in verbs:
        for child in sentence.children(verb.id):
            if child.id in verb_ids:
                continue
            before = [v.id for v in verbs if v.id < child.id]
            movable = child.deprel.split(":")[0] not in ("aux", "advmod", "nsubj", "cc", "punct")
            owner = max(before) if before and movable else verb.id
            owned[owner].append(child)
    return {v: tuple(sorted(ws, key=lambda w: w.id)) for v, ws in owned.items()}


def with_numbers(arguments: list[Argument], numbers: list[Word]) -> list[Argument]:
    """Return the arguments with stray number words given to the noun right after them."""
    out = list(arguments)
    for number in numbers:
        after = [i for i, a in enumerate(out) if a.mention.head > number.id]
        if not after:
            continue
        index = min(after, key=lambda i: out[i].mention.head)
        if out[index].mention.number is None:
            value = number_value([number.text])
            out[index] = replace(out[index], mention=replace(out[index].mention, number=value))
    return out


PARTICLES = frozenset({"up", "down", "over", "away", "out", "back"})


def particles_as_core(arguments: tuple[Argument, ...]) -> tuple[Argument, ...]:
    """Return the arguments with "up" of "pick up the cup", read as its preposition, dropped."""
    return tuple(
        replace(a, case=None) if a.case in PARTICLES and not a.relative else a for a in arguments
    )


def of_phrases(arguments: list[Argument]) -> tuple[Argument, ...]:
    """Return the arguments with "of X" on the verb read as the object or the source.

    "move the can of pepsi" with "can" taken for an auxiliary leaves "of pepsi" on the
    verb: with no other object it is the object; "grab a water out of the fridge" with
    "out" taken for an adverb leaves "of the fridge": with an object it is the source.
    """
    has_object = any(a.case is None and a.relation in ("obj", "iobj") for a in arguments)
    out: list[Argument] = []
    for argument in arguments:
        if argument.case == "of":
            container = next(
                (i for i, a in enumerate(out) if a.case is None and _is_wrapper_noun(a.mention)),
                None,
            )
            if container is not None and argument.mention.top == "object":
                # "a glass of water" with "of water" hung on the verb: the water is meant
                wrapper = out[container].mention
                out[container] = replace(
                    out[container],
                    mention=replace(
                        argument.mention,
                        determiner=wrapper.determiner or argument.mention.determiner,
                        number=argument.mention.number or wrapper.number,
                    ),
                )
                continue
            argument = replace(argument, case="out of" if has_object else None)
            has_object = True
        out.append(argument)
    return tuple(out)


def _is_wrapper_noun(mention: Mention) -> bool:
    head = mention.text.lower().split()[-1] if mention.text else ""
    return any(w in (head, head.rstrip("s")) for w in (*CONTAINER_WORDS, *QUANTITY_WORDS))
