"""A thing named first and then pointed back to: "the big red book, bring it to James".

Spoken English puts the topic up front and refers to it with "it" or "them" in the
command after the comma (left dislocation). The models read the phrase before the comma
as a subject and "it" as a pronoun with nothing to stand for, so the robot asked what
"it" means. Said in the command's own place, the phrase is read as the thing itself:
"bring the big red book to James".
"""

from __future__ import annotations

import re

from kb.lexicon_words import VERBS

# The phrase up front: a determiner or owner, then a few words, then the comma.
_DISLOCATED = re.compile(
    r"^\s*(?P<thing>(?:the|my|your|his|her|our|their|that|this|these|those|a|an|some|"
    r"[A-Z][a-z]+'s)"
    r"(?:\s+[\w'-]+){1,5}?)\s*,\s*(?P<rest>.+)$",
    re.IGNORECASE,
)
# Words of a statement ("the cup is in the kitchen, ..."), never of a thing's name.
_SAYING_WORDS = frozenset({
    "is", "are", "was", "were", "am", "be", "been", "has", "have", "had", "sits", "sit",
    "lies", "lie", "stands", "stand", "left", "can", "could", "will", "would", "should",
    "must", "may", "might", "do", "does", "did", "not", "looks", "seems", "needs", "wants",
})
_POINTER = re.compile(r"\b(?:it|them)\b", re.IGNORECASE)


def with_topic_in_place(text: str) -> str:
    """Return ``text`` with a thing said before the command put where its "it" or
    "them" is; ``text`` itself where the command does not point back to it."""
    match = _DISLOCATED.match(text)
    if match is None:
        return text
    thing, rest = match["thing"], match["rest"]
    words = thing.lower().split()
    if any(w in VERBS or w in _SAYING_WORDS or w.endswith("'s") for w in words[1:]):
        # "the cup is in the kitchen, bring it": the phrase says something of its own
        return text
    opening = rest.split()[0].lower().strip(",.!?")
    if opening in ("it", "them", "and", "then"):
        return text  # "the cup, it is on the table": a statement about it
    pointer = _POINTER.search(rest)
    if pointer is None:
        return text
    lowered = thing if words[0].endswith("'s") else thing[0].lower() + thing[1:]
    return rest[:pointer.start()] + lowered + rest[pointer.end():]
