"""Typing slips in the names of things and in verbs: "bring me the book from the
nighstand", "brign me a coke", "go to the livingroom".

A word the lexicon does not know is read as the one known word a slip away (a letter
left out, added, changed, or two swapped), when exactly one is that near, or as the
two known words it runs together ("livingroom"); the robot then says how it read the
word, so a wrong guess is seen before the robot sets off.

Before parsing, a word that is in neither the lexicon nor the list of English words
(english_words.txt, chatbot/nlu/training/word_list.py) is mended so, short words too
("fnid Mary", "gve james an aple", "cna you"): such a word is a slip, not a word the
robot has no use for ("mug", "cap" are on the list and stay). The word meant may be a
word of the request's frame ("the", "can", "you") or of a longer name ("livng room").
After a reading fails, a word of five letters or more that is on the list may still be
mended ("nighstand"); a shorter one is left alone there ("cap" is a slip from "cup" and
from "can").
"""

from __future__ import annotations

import re
from functools import cache
from pathlib import Path

from chatbot.nlu.idioms import is_bare_contraction
from kb.lexicon import Lexicon, plural_of
from kb.lexicon_words import AFTER_GO_VERBS, NOT_THINGS, PHRASAL_VERBS, STAY_VERBS, VERBS

VERB_WORDS = frozenset(
    {*VERBS, *(verb for verb, _ in PHRASAL_VERBS), *AFTER_GO_VERBS, *STAY_VERBS}
)
_ENDINGS = ("s", "es", "d", "ed", "ing")

MIN_LENGTH = 5
"""Words shorter than this are never corrected."""
TWO_SLIPS_FROM = 9
"""Words this long may be two slips away from the word meant ("refridgerater")."""


MIN_SLIP_LENGTH = 3
"""Words shorter than this are never mended before parsing ("u", "ur" are chat)."""
FRAME_WORDS = frozenset({
    "the", "you", "can", "could", "would", "will", "get", "me", "and", "her", "him",
    "them", "it", "my", "your", "his", "from", "for", "with", "some", "one", "two",
    "three", "please", "there", "here", "this", "that", "then", "back", "into", "onto",
    "next", "what", "where", "when", "want", "need", "like", "wants", "needs",
})
"""Words of a request's frame a slip may be meant for ("teh", "cna", "yuo")."""
_WORD = re.compile(r"[A-Za-z]+(?:'[A-Za-z]+)?")


@cache
def english_words() -> frozenset[str]:
    """Return the English words that are no slips (chatbot/nlu/english_words.txt)."""
    listed = Path(__file__).with_name("english_words.txt").read_text(encoding="utf-8")
    return frozenset(listed.split())


def mended_slips(text: str, lexicon: Lexicon) -> tuple[str, tuple[tuple[str, str], ...]]:
    """Return ``text`` with each word that is no English word read as the one known word
    a slip away, and the (typed, meant) pairs mended."""
    slips: list[tuple[str, str]] = []
    for typed in dict.fromkeys(_WORD.findall(text)):
        meant = _slip_of(typed, lexicon)
        if meant is not None:
            slips.append((typed, meant))
            text = corrected(text, typed, meant)
    return text, tuple(slips)


def _slip_of(typed: str, lexicon: Lexicon) -> str | None:
    word = typed.lower()
    if len(word) < MIN_SLIP_LENGTH or not word.isalpha() or word in english_words():
        return None
    if word in NOT_THINGS:
        return None  # "a hug" is said as meant, no slip of "a mug"
    unstretched = _unstretched(word, lexicon)
    if unstretched is not None:
        return unstretched
    if word in FRAME_WORDS or lexicon.sense(word) is not None or _is_verb_form(word):
        return None
    if is_bare_contraction(word):
        return None  # "youre", "dont": read as typed with the apostrophe (idioms.py)
    if len(word) >= MIN_LENGTH:
        joined = run_together(word, lexicon)
        if joined is not None:
            return joined
    return _nearest(word, known_words(lexicon) | FRAME_WORDS | phrase_words(lexicon))


_STRETCH = re.compile(r"([a-z])\1{2,}")


def _unstretched(word: str, lexicon: Lexicon) -> str | None:
    """Return the word a letter held down stretched ("pleeeease", "sooo", "cokeee"):
    the run of three or more said once or twice, where that is a word."""
    if not _STRETCH.search(word):
        return None
    for times in (r"\1", r"\1\1"):
        plain = _STRETCH.sub(times, word)
        if len(plain) < MIN_SLIP_LENGTH:
            continue  # "cccc" is no word held down
        if plain in english_words() or lexicon.sense(plain) is not None:
            return plain
    return None


def phrase_words(lexicon: Lexicon) -> frozenset[str]:
    """Return the words of the lexicon's phrases of several words ("livng room": the
    "living" of "living room")."""
    phrases = (*lexicon.type_words, *lexicon.entity_words)
    return frozenset(w for p in phrases if " " in p for w in p.split() if w.isalpha())


def slips_between(typed: str, known: str, most: int) -> int:
    """Return the edits (insert, delete, change, swap of neighbours) from ``typed`` to
    ``known``, or ``most + 1`` once there must be more than ``most``."""
    if abs(len(typed) - len(known)) > most:
        return most + 1
    before: list[int] = []
    row = list(range(len(known) + 1))
    for i, a in enumerate(typed, start=1):
        current = [i] + [0] * len(known)
        for j, b in enumerate(known, start=1):
            current[j] = min(current[j - 1] + 1, row[j] + 1, row[j - 1] + (a != b))
            if i > 1 and j > 1 and a == known[j - 2] and typed[i - 2] == b:
                current[j] = min(current[j], before[j - 2] + 1)
        if min(current) > most:
            return most + 1
        before, row = row, current
    return row[-1]


def known_words(lexicon: Lexicon) -> frozenset[str]:
    """Return the one-word phrases the lexicon knows (types, synonyms, names) and the
    action verbs."""
    phrases = (*lexicon.type_words, *lexicon.entity_words)
    return frozenset(p for p in phrases if p.isalpha()) | VERB_WORDS


def nearest_word(typed: str, lexicon: Lexicon) -> str | None:
    """Return the one known word a slip or two away from ``typed``, or the known
    two-word phrase it runs together ("livingroom"), if there is one."""
    word = typed.lower()
    if len(word) < MIN_LENGTH or not word.isalpha() or lexicon.sense(word) is not None:
        return None
    if word in NOT_THINGS:
        return None
    if _is_verb_form(word):
        return None  # "placed", "brings": the verb itself, not a slip from another word
    joined = run_together(word, lexicon)
    if joined is not None:
        return joined
    nearest = _nearest(word, known_words(lexicon))
    # a plural the lexicon does not read as one ("glasses", no cups): a word of its own
    return None if nearest == word else nearest


def _nearest(word: str, known: frozenset[str]) -> str | None:
    """Return the one word of ``known`` fewest slips from ``word`` (one, two for a long
    word), or None if none is that near or two are as near (and neither is ``word``'s
    letters in another order)."""
    most = 2 if len(word) >= TWO_SLIPS_FROM else 1
    # a slip in a plural is one slip from the plural, not from the word ("oragnes")
    forms = known | _plurals(known)
    scored = [(slips_between(word, k, most), k) for k in forms if len(k) >= MIN_SLIP_LENGTH]
    near = sorted((slips, k) for slips, k in scored if slips <= most)
    if not near:
        return None
    nearest = [k for slips, k in near if slips == near[0][0]]
    if len(nearest) > 1:
        # two as near: letters typed in the wrong order are the likelier slip ("teh" is
        # "the", not "tea")
        anagrams = [k for k in nearest if sorted(k) == sorted(word)]
        # a word and its plural as near ("appls": apple or apples): the plural where
        # the slip ends in "s"
        singulars = [k for k in nearest if plural_of(k) in nearest]
        if not anagrams and len(nearest) == 2 and len(singulars) == 1:
            single = singulars[0]
            anagrams = [plural_of(single) if word.endswith("s") else single]
        nearest = anagrams
    return nearest[0] if len(nearest) == 1 else None


@cache
def _plurals(known: frozenset[str]) -> frozenset[str]:
    return frozenset(plural_of(k) for k in known)


def run_together(word: str, lexicon: Lexicon) -> str | None:
    """Return the known phrase of two words that ``word`` writes as one, if one does."""
    phrases = (*lexicon.type_words, *lexicon.entity_words)
    found = {p for p in phrases if len(p.split()) == 2 and p.replace(" ", "") == word}
    return found.pop() if len(found) == 1 else None


def _is_verb_form(word: str) -> bool:
    return word in VERB_WORDS or any(
        word.endswith(end) and word[: -len(end)] in VERB_WORDS for end in _ENDINGS
    )


def corrected(text: str, typed: str, meant: str) -> str:
    """Return ``text`` with the word ``typed`` (any case) as ``meant``."""
    return re.sub(rf"\b{re.escape(typed)}\b", meant, text, flags=re.IGNORECASE)


def correction_text(corrections: tuple[tuple[str, str], ...]) -> str:
    """Return what the robot says of the words it read as others (none: "")."""
    if not corrections:
        return ""
    read = ", ".join(f"'{typed}' as '{meant}'" for typed, meant in corrections)
    return f"(I read {read}.)"
