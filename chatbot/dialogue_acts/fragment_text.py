"""The words of a fragment as it is read: hedges taken off, a contraction after a thing
split, a slip in a word of a known phrase mended."""

from __future__ import annotations

from chatbot.dialogue_acts.fragment_words import (
    ARTICLES,
    FILLERS,
    HEDGES,
    MARKERS,
    NEGATIONS,
    PREPOSITIONS,
    WANTING,
)
from chatbot.nlu.answers import words_of
from chatbot.nlu.asides import is_aside
from chatbot.nlu.spelling import MIN_LENGTH, slips_between
from chatbot.nlu.wordtests import is_attribute_text
from kb.lexicon import Lexicon, verb_action


def fragment_words(text: str, lexicon: Lexicon) -> list[str]:
    """Return the lower-case words of a fragment, ready to be read one by one."""
    said = _without_reasons(text)
    return _split_contractions(_mended(_without_hedges(words_of(said)), lexicon), lexicon)


def _without_reasons(text: str) -> str:
    """Return the text without the reasons said after its first piece ("not a coke
    though, I've had three today", "not the green, that's Mary's")."""
    first, *rest = text.split(",")
    # "..., not Mary" takes something back: it is part of the fragment
    kept = [piece for piece in rest
            if not is_aside(piece) or tuple(words_of(piece)[:1]) in MARKERS
            or piece.split()[:1] == ["not"]]  # "..., sorry", "..., no, two": what it does
    return ",".join([first, *kept])


def _without_hedges(words: list[str]) -> list[str]:
    """Return the words without the hedges that leave what is named as it is ("an apple
    *maybe*", "an orange *I think*")."""
    out: list[str] = []
    index = 0
    while index < len(words):
        hedge = next((len(h) for h in HEDGES if tuple(words[index : index + len(h)]) == h), 0)
        if hedge:
            index += hedge
            continue
        out.append(words[index])
        index += 1
    return out


def _split_contractions(words: list[str], lexicon: Lexicon) -> list[str]:
    """Return the words with "'s" after a thing read as "is" ("water's fine"): only a
    person's name takes "'s" as whose."""
    out: list[str] = []
    for word in words:
        sense = lexicon.sense(word[:-2]) if word.endswith("'s") else None
        if sense is not None and sense.top not in ("human",) or word[:-2] in _OWN_WORDS:
            out.extend((word[:-2], "is"))  # "water's fine", "mine's a green one"
        else:
            out.append(word)
    return out


_OWN_WORDS = frozenset({"mine", "yours", "hers", "his", "theirs", "ours"})


def _mended(words: list[str], lexicon: Lexicon) -> list[str]:
    """Return the words with a slip in a word of a known phrase mended ("the dinning
    table"): only a word no rule here knows, one slip from exactly one phrase word."""
    vocabulary = {w for phrase in (*lexicon.type_words, *lexicon.entity_words)
                  for w in phrase.split()}
    known = (vocabulary | FILLERS | WANTING | NEGATIONS | PREPOSITIONS | set(ARTICLES)
             | {w for marker in MARKERS for w in marker})
    out = []
    for word in words:
        if len(word) < MIN_LENGTH or word in known or not word.isalpha() or _is_word(word):
            out.append(word)
            continue
        near = [w for w in vocabulary if slips_between(word, w, 1) <= 1]
        out.append(near[0] if len(near) == 1 else word)
    return out


def _is_word(word: str) -> bool:
    """Return True for a colour, a size, a number or a verb: no slip to mend."""
    return is_attribute_text(word) or verb_action(word) is not None
