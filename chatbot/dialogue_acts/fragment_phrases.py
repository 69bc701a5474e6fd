"""Phrases a fragment names a place or thing with that are no word of the lexicon alone:
"the guest one" (the guest bed), "next to them" (where the task's things go), and
whether a name is furniture ("the bed in the bedroom": which bed, not a second place).
"""

from __future__ import annotations

from chatbot.nlu.coref import Discourse
from kb.lexicon import Lexicon, Sense

_BESIDE = (("next", "to"), ("beside",), ("with",), ("by",), ("alongside",), ("near",))
_THE_TASKS_THINGS = frozenset({"them", "it", "those", "that", "these", "this"})


def same_place_at(words: list[str], index: int) -> int:
    """Return how many words say "beside the task's things" at ``index`` ("next to
    them", "with it"), 0 if none do."""
    for lead in _BESIDE:
        end = index + len(lead)
        if tuple(words[index:end]) == lead and end < len(words) and (
            words[end] in _THE_TASKS_THINGS
        ):
            return len(lead) + 1
    return 0


def named_with_one(
    words: list[str], index: int, lexicon: Lexicon, discourse: Discourse
) -> Sense | None:
    """Return the one thing of the house whose name is the word and the noun that "one"
    stands for, a noun said before ("put it on the bed" ... "the guest one": the guest
    bed; "the table" ... "the dining one": the dining table)."""
    if index + 1 >= len(words) or words[index + 1] != "one":
        return None
    said = {(m.name or "").replace("_", " ").split()[-1:][0] for m in discourse.mentions
            if m.name}
    named = {entity for phrase, entity in lexicon.entity_words.items()
             if phrase.split()[:1] == [words[index]] and len(phrase.split()) == 2
             and phrase.split()[1] in said}
    if len(named) != 1:
        return None
    return lexicon.sense(next(iter(named)).replace("_", " "))


def is_furniture(name: str | None, lexicon: Lexicon) -> bool:
    sense = lexicon.sense((name or "").replace("_", " "))
    return sense is not None and sense.top == "furniture"
