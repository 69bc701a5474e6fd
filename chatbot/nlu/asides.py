"""Asides: what people say around a command that is said to nobody in particular.

People give reasons, comments and complaints beside what they ask: "find the keys, I've
lost them again", "fetch four cups for the dining table, we've got guests", "could you
bring it to me? I want to wash it", "scratch the red one, it's too heavy". Read as part
of the command, the aside's verb is a task the robot lacks ("I can't lose") or its
words go unread, and the whole request is refused.

An aside is a piece of the line (a sentence, or the part after a comma, a dash or a
"because") that opens with someone other than the robot as its subject ("I", "we",
"it", "his battery", "Mary") or with a reason ("because", "since", "as"). The
understander drops asides only where the line as said was not understood, and only
keeps the result where the rest is: a line understood as said never loses a word.
"""

from __future__ import annotations

import re

# a piece begins after the end of a sentence, a comma, a semicolon or a dash
_PIECE_BREAK = re.compile(
    r"(?<=[.!?])\s+|\s*[,;]\s*|\s+[-\u2013\u2014]+\s+"
    r"|\s+(?=(?:but|because|cos|coz|cause|since)\s)", re.IGNORECASE)

_REASON_LEADS = ("because", "cause", "'cause", "cos", "coz", "since", "as", "if", "sorry",
                 "apologies")
_JOINERS = ("and", "but", "so", "though", "although", "coz")
_PERSONAL_SUBJECTS = frozenset({
    "i", "i'm", "im", "i've", "ive", "i'd", "i'll", "we", "we're", "we've", "we'd",
    "he", "he's", "he'd", "she", "she's", "she'd", "it", "it's", "its", "they",
    "they're", "they've", "that's", "there's", "this", "that",
})
_POSSESSIVES = frozenset({"my", "his", "her", "our", "their", "your"})
# a subject said with its verb ("his battery's dead", "the tea is cold", "Mary says")
_SAYS = re.compile(
    r"^(?:\w+'s|\w+\s+(?:is|are|was|were|has|have|had|looks?|seems?|says?|said|thinks?|"
    r"wants?|needs?|keeps?)\b)", re.IGNORECASE)
# a request in the first person is a command, not an aside: "I'd like a coke", "I need
# you to find Mary", "can I get an apple"
_REQUEST = re.compile(
    r"^(?:\w+'?d\s+(?:like|love)|\w+\s+would\s+(?:like|love)|\w+\s+(?:could\s+use|"
    r"(?:wants?|needs?)\s+(?:a|an|some|the|my|his|her|their|one|two|three|you\s+to))\b|"
    r"(?:can|could|may)\s+i\b|i'?ll\s+(?:have|take))",
    re.IGNORECASE)


def without_asides(text: str) -> str | None:
    """Return the text without its asides, None where it has none (or is all asides)."""
    pieces = [p for p in _PIECE_BREAK.split(text.strip()) if p]
    kept = [p for p in pieces if not is_aside(p)]
    if len(kept) == len(pieces) or not kept:
        return None
    return ", ".join(p.rstrip(".!?") for p in kept)


# where someone or something is, said beside the command, is a hint to keep ("find James,
# he might be in the kitchen")
_WHERE = re.compile(
    r"\b(?:is|are|'s|'re|be|was|were|sits?|lies?|left)\b.*\b(?:in|on|at|by|near|under|"
    r"behind|beside|upstairs|downstairs)\b")


# the choice left to the robot: "any of them is fine", "either will do", "whichever"
_CHOICE_LEFT_OPEN = re.compile(
    r"^(?:any|either|whichever|whatever|both)\b.*\b(?:fine|ok|okay|do|works?|matters?|good)$")


def is_aside(piece: str) -> bool:
    """Return True for a piece said about someone or something, not to the robot."""
    words = piece.lower().rstrip(".!?").split()
    while words and words[0] in _JOINERS:
        words = words[1:]
    if not words:
        return False
    said = " ".join(words)
    if _REQUEST.match(said) or _WHERE.search(said):
        return False
    if words[0] in _REASON_LEADS or _CHOICE_LEFT_OPEN.match(said):
        return True
    if words[0] in _PERSONAL_SUBJECTS:
        return len(words) > 1
    if words[0] in _POSSESSIVES and len(words) > 2:
        return bool(_SAYS.match(" ".join(words[1:])))
    return False
