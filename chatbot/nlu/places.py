"""Where a noun phrase says something is: prepositions, "on top of", relative clauses.

An Argument is a nominal dependent of a clause verb with its preposition; its places
are the prepositional phrases hung on it ("the cup *on the table*") or said in a
relative clause ("the orange *that is in the fridge*").
"""

from __future__ import annotations

from dataclasses import dataclass

from chatbot.nlu.mentions import Mention, MentionKind, mention_at
from chatbot.nlu.parse import Sentence, Word
from kb.lexicon import Lexicon

NOMINAL_UPOS = frozenset({"NOUN", "PROPN", "PRON", "NUM", "X", "ADJ", "SYM"})
# Nouns that stand for a relation inside a preposition: "on top of", "in front of".
# "to" tagged PART and hung as mark: still the preposition of its noun
_PREPOSITIONS = frozenset({"to", "from", "in", "on", "at", "into", "onto", "for", "off"})
RELATIONAL_NOUNS = frozenset({"top", "front", "side", "inside", "middle", "back", "bottom"})


@dataclass(frozen=True)
class Argument:
    """A nominal dependent of a clause verb: the mention and its preposition."""

    mention: Mention
    case: str | None
    """The preposition(s), lower case ("to", "out of", "on top of"); None for a core one."""
    relation: str
    """The UD relation without its subtype ("obj", "iobj", "obl", ...)."""
    conjuncts: tuple[Mention, ...] = ()
    """Coordinated mentions ("a coke and a beer") that share the role."""
    relative: bool = False
    """A place said in a relative clause ("that is in the fridge")."""
    places: tuple[Argument, ...] = ()
    """Places hung on this noun: "the cup *on the table*", "the table *to the shelf*"."""
    coordinated: bool = False
    """It has its own "and"/"or": a conjunct the parser hung on the verb."""


def places_of(
    sentence: Sentence, index: int, word: Word, lexicon: Lexicon, verb_ids: set[int],
    depth: int,
) -> tuple[Argument, ...]:
    """Return the places said on a noun: nmod with a preposition, or in a relative clause."""
    if depth > 2:
        return ()
    found: list[Argument] = []
    for child in sentence.children(word.id):
        if child.id in verb_ids or child.upos not in NOMINAL_UPOS | {"VERB", "AUX"}:
            continue
        base = child.deprel.split(":")[0]
        case = case_words(sentence, child)
        if base == "nmod" and case is not None and case != "of":
            inner = _relational(sentence, child, case)
            target, case = inner if inner is not None else (child, case)
            found.append(
                Argument(
                    mention_at(sentence, target, lexicon, index), case, "nmod",
                    places=places_of(sentence, index, target, lexicon, verb_ids, depth + 1),
                )
            )
        elif base == "acl" and not _about_a_person(sentence, word, child, lexicon):
            found.extend(_relativeplaces_of(sentence, index, child, lexicon))
    return tuple(found)


def _about_a_person(sentence: Sentence, noun: Word, clause_head: Word, lexicon: Lexicon) -> bool:
    """Return True for "who is on the sofa" hung on a thing: it says where a person is."""
    if not any(
        c.deprel.startswith("nsubj") and c.text.lower() in ("who", "whom")
        for c in sentence.children(clause_head.id)
    ):
        return False
    sense = lexicon.sense(noun.text)
    return sense is None or sense.top != "human"


def _relativeplaces_of(
    sentence: Sentence, index: int, clause_head: Word, lexicon: Lexicon
) -> list[Argument]:
    """Return the place of "that is in the fridge" / "that I left on the table"."""
    candidates = [clause_head, *sentence.children(clause_head.id)]
    for word in candidates:
        case = case_words(sentence, word)
        if case is not None and case != "of" and word.upos in NOMINAL_UPOS:
            mention = mention_at(sentence, word, lexicon, index)
            return [Argument(mention, case, "acl", relative=True)]
    return []


def _relational(sentence: Sentence, word: Word, case: str) -> tuple[Word, str] | None:
    """Return (the real place, "on top of") for "on top of the table"."""
    if word.lemma.lower() not in RELATIONAL_NOUNS:
        return None
    inner = of_nominal(sentence, word)
    return None if inner is None else (inner, f"{case} {word.lemma.lower()} of")


def case_words(sentence: Sentence, word: Word) -> str | None:
    """Return the prepositions of a nominal, multiword ones joined ("out of", "next to")."""
    words: list[str] = []
    for child in sentence.children(word.id):
        if child.deprel == "case" or (
            child.deprel == "mark" and (child.upos == "ADP" or child.text.lower() in _PREPOSITIONS)
        ):
            words.append(child.text.lower())
            words.extend(g.text.lower() for g in sentence.children(child.id) if g.deprel == "fixed")
    if words == ["of"] and _out_before(sentence, word):
        return "out of"  # "take the soup out of the cupboard" with "out" read as a particle
    return " ".join(words) if words else None


def _out_before(sentence: Sentence, word: Word) -> bool:
    """Return True if the "of" of ``word`` comes right after a particle "out"."""
    of = next(c for c in sentence.children(word.id) if c.text.lower() == "of")
    if of.id < 2:
        return False
    before = sentence.word(of.id - 1)
    return before.text.lower() == "out" and before.deprel in ("compound:prt", "advmod")


def of_nominal(sentence: Sentence, word: Word) -> Word | None:
    for child in sentence.children(word.id):
        if child.deprel.startswith("nmod") and case_words(sentence, child) == "of":
            return child
    return None


def is_relative_place(sentence: Sentence, word: Word) -> bool:
    """Return True for "(that is) in the fridge" hung on the verb instead of the noun."""
    children = sentence.children(word.id)
    has_subject = any(
        c.deprel.startswith("nsubj") and c.text.lower() in ("that", "which", "who")
        for c in children
    )
    return has_subject and case_words(sentence, word) is not None


def goes_with_someone(arguments: tuple[Argument, ...]) -> bool:
    """Return True when one of a verb's arguments is a person it goes with ("with Robin")."""
    people = (MentionKind.SPEAKER, MentionKind.UNKNOWN_NAME)
    return any(
        a.case == "with"
        and (
            a.mention.kind in people
            or a.mention.top == "human"
            or (a.mention.pronoun or "") in ("her", "him", "them", "us")
        )
        for a in arguments
    )
