"""Counts that are no whole number of things: "-3", "2.5", "0x10", "½", "zero", "1e3".

Read as words, such a count used to vanish (and the robot fetched one) or became a
person ("Who is zero?"). The robot fetches whole things, one to MAX_COUNT of them, so
any other count is named back to the person before anything is parsed.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass

from asp.goals import MAX_COUNT
from kb.lexicon import number_value
from kb.lexicon_words import DIGITS, NUMBER_WORDS

_NOT_WHOLE = (
    re.compile(r"[-+\u2212\u2013]\d[\d,]*(?:\.\d+)?"),  # -3, +2, −1
    re.compile(r"\d*\.\d+"),  # 2.5, .5
    re.compile(r"\d+,\d{1,2}"),  # 2,5 (a decimal comma; "1,000" has three digits)
    re.compile(r"0[xXbBoO][0-9a-fA-F]+"),  # 0x10, 0b11
    re.compile(r"\d+(?:\.\d+)?[eE][-+]?\d+"),  # 1e3
    re.compile(r"\d+[/\u2044]\d+"),  # 1/2, 1⁄2
    re.compile(r"0+"),
)
_NOT_WHOLE_WORDS = frozenset(
    {"zero", "none", "minus", "negative", "half", "halves", "quarter", "quarters", "fraction"}
)
_EDGES = ".,!?;:\"'()[]{}"
# "½" reaches the reader as NFKC's "1⁄2" in the chat: named back as the glyph typed
_GLYPHS = {
    unicodedata.normalize("NFKC", chr(code)): chr(code)
    for code in (*range(0xBC, 0xBF), *range(0x2150, 0x215F))
}


@dataclass(frozen=True)
class BadCount:
    """A count as typed, and whether it is too big or a range (else no whole number)."""

    typed: str
    too_big: bool = False
    range: bool = False
    """"3 or 4", "two to three": the robot fetches an exact number."""


def bad_count(text: str) -> BadCount | None:
    """Return the first count in ``text`` that is not a whole number from 1 up, or None.

    ``text`` is what was typed (before NFKC), so "½" is named back as typed.
    """
    ranged = _range(text)
    if ranged is not None:
        return BadCount(ranged, range=True)
    text = _HALF_A_DOZEN.sub("six", text)  # a whole number said in halves
    for raw in text.split():
        token = raw.strip(_EDGES) or raw
        lower = token.lower()
        if any(unicodedata.name(ch, "").startswith("VULGAR FRACTION") for ch in token):
            return BadCount(token)
        if lower in _NOT_WHOLE_WORDS or any(p.fullmatch(token) for p in _NOT_WHOLE):
            return BadCount(_GLYPHS.get(token, token))
        parts = lower.split("-")
        if len(parts) == 2 and all(p in NUMBER_WORDS for p in parts):
            # "twenty-five": the parser keeps only "five", so the count is judged here
            value = number_value(parts)
            if value is not None and value > MAX_COUNT:
                return BadCount(token, too_big=True)
        plain = token.replace(",", "")
        if plain.isdigit() and not DIGITS.match(plain):
            return BadCount(token, too_big=True)  # past 15 digits the lexicon reads none
    return None


_HALF_A_DOZEN = re.compile(r"\bhalf\s+a\s+dozen\b", re.IGNORECASE)
_COUNT = r"(?:\d+|" + "|".join(sorted(NUMBER_WORDS, key=len, reverse=True)) + r")"
_RANGE = re.compile(rf"\b{_COUNT}\s*(?:-|\u2013|\s(?:or|to)\s)\s*{_COUNT}\b", re.IGNORECASE)


def _range(text: str) -> str | None:
    """Return "3 or 4" / "two to three" / "3-4" as typed, None if the text has none."""
    found = _RANGE.search(text)
    if found is None:
        return None
    words = re.split(r"\s*(?:-|\u2013|\s(?:or|to)\s)\s*", found.group().lower())
    if len(words) == 2 and all(number_value([w]) is not None for w in words):
        # "twenty-five" is one number: only a range when the second is not the units
        if "-" in found.group() and not all(w.isdigit() for w in words):
            return None
        return found.group()
    return None
