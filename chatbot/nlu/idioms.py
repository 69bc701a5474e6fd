"""Set phrases the parser was never shown, put in words it reads well before parsing.

The shipped models learnt from EWT and generated commands, where "something" is rare:
"bring me something to drink" came out with "something" as a verb. Each idiom here
says the same thing in a phrase the models parse right ("bring me a drink").
"""

from __future__ import annotations

import re

_IDIOMS = (
    (re.compile(r"\b(?:some|any)thing\s+to\s+drink\b", re.IGNORECASE), "a drink"),
    (re.compile(r"\b(?:some|any)thing\s+to\s+eat\b", re.IGNORECASE), "some food"),
    # "a beer n a cup": chat shorthand for "and"
    (re.compile(r"(?<=\s)n(?=\s)"), "and"),
    # the tokenizer leaves "pepsi;" one word in "an orange; a pepsi; a bowl"
    (re.compile(r"(?<=\w);"), " ;"),
)


def in_plain_words(text: str) -> str:
    """Return ``text`` with each idiom in its plain phrasing."""
    for pattern, plain in _IDIOMS:
        text = pattern.sub(plain, text)
    return text
