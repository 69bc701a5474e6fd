"""Typing slips in the names of things: "bring me the book from the nighstand".

A word the lexicon does not know is read as the one known word a slip away (a letter
left out, added, changed, or two swapped), when exactly one is that near; the robot
then says how it read the word, so a wrong guess is seen before the robot sets off.
Short words are left alone: "cap" is a slip from "cup" and from "can", and a word of
four letters or fewer is as likely a new word as a slip.
"""

from __future__ import annotations

import re

from kb.lexicon import Lexicon

MIN_LENGTH = 5
"""Words shorter than this are never corrected."""
TWO_SLIPS_FROM = 9
"""Words this long may be two slips away from the word meant ("refridgerater")."""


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
    """Return the one-word phrases the lexicon knows (types, synonyms, names)."""
    phrases = (*lexicon.type_words, *lexicon.entity_words)
    return frozenset(p for p in phrases if p.isalpha())


def nearest_word(typed: str, lexicon: Lexicon) -> str | None:
    """Return the one known word a slip or two away from ``typed``, if there is one."""
    word = typed.lower()
    if len(word) < MIN_LENGTH or not word.isalpha() or lexicon.sense(word) is not None:
        return None
    most = 2 if len(word) >= TWO_SLIPS_FROM else 1
    scored = [(slips_between(word, known, most), known) for known in known_words(lexicon)]
    near = sorted((slips, known) for slips, known in scored if slips <= most)
    if not near or (len(near) > 1 and near[0][0] == near[1][0]):
        return None
    return near[0][1]


def corrected(text: str, typed: str, meant: str) -> str:
    """Return ``text`` with the word ``typed`` (any case) as ``meant``."""
    return re.sub(rf"\b{re.escape(typed)}\b", meant, text, flags=re.IGNORECASE)


def correction_text(corrections: tuple[tuple[str, str], ...]) -> str:
    """Return what the robot says of the words it read as others (none: "")."""
    if not corrections:
        return ""
    read = ", ".join(f"'{typed}' as '{meant}'" for typed, meant in corrections)
    return f"(I read {read}.)"
