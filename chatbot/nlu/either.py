"""A choice of kinds left to the robot: "an apple or an orange, either's fine".

One thing is asked for, of whichever kind the robot finds; the planner takes a kind, so
the choice is read as the narrowest kind both are of ("a fruit"). Kinds with nothing
narrower than "object" in common ("a coke or a book") are left as said.
"""

from __future__ import annotations

import re

from asp.run.report import indefinite_article
from kb.lexicon import Lexicon

_EITHER = re.compile(
    r"\b(?P<article>a|an|one|some)\s+(?P<first>[a-z]+)\s*,?\s+or\s+(?:a|an|some)\s+"
    r"(?P<second>[a-z]+)\b(?P<fine>\s*,?\s*(?:either(?:'s|\s+is|\s+one)?|whichever|any)"
    r"(?:\s+(?:is\s+)?(?:fine|ok|okay|will\s+do|works))?)?",
    re.IGNORECASE)


def with_either_kind(text: str, lexicon: Lexicon) -> str:
    """Return the text with "an apple or an orange" said as "a fruit", where both kinds
    are things of one narrower kind; and "anything but a coke" as "a drink"."""
    text = _ANYTHING_BUT.sub(lambda match: _wider_kind(match, lexicon), text)
    return _EITHER.sub(lambda match: _common_kind(match, lexicon), text)


# what is not wanted, of a kind: "anything but a coke", "something other than an apple"
_ANYTHING_BUT = re.compile(
    r"(?:,\s*)?\b(?:anything|something|any\s+drink|any\s+fruit)\s+(?:but|except|apart\s+from|"
    r"other\s+than|besides)\s+(?:(?:a|an|the|some)\s+)?(?P<kind>[a-z]+)\b", re.IGNORECASE)


def _wider_kind(match: re.Match[str], lexicon: Lexicon) -> str:
    """Return "a drink" for "anything but a coke": one of the kind above the one not
    wanted (the planner cannot leave one kind out); the words as said where that kind
    is the top kind of things."""
    sense = lexicon.sense(match.group("kind").lower())
    if sense is None or sense.is_entity or sense.top != "object":
        return match.group(0)
    parent = lexicon.types.parent(sense.name)
    if parent is None or parent == "object":
        return match.group(0)
    said_before = match.string[: match.start()].lower()
    if re.search(rf"\b{re.escape(parent.replace('_', ' '))}s?\b", said_before):
        return ""  # "bring me a drink, anything but a coke": the drink said already
    return (", " if match.group(0).startswith(",") else "") + one_of_kind(parent)


def _common_kind(match: re.Match[str], lexicon: Lexicon) -> str:
    shared = kind_of_either(match.group("first"), match.group("second"), lexicon)
    return match.group(0) if shared is None else one_of_kind(shared)


def one_of_kind(kind: str) -> str:
    """Return the kind as one thing of it is said ("a fruit", "an apple")."""
    word = kind.replace("_", " ")
    return f"{indefinite_article(word)} {word}"


_OR_ELSE = re.compile(
    r"^(?:(?:oh|or|and|well)[\s,]+)*or\s+(?:a|an|some)\s+(?P<other>[a-z]+)"
    r"(?:\s*,?\s*(?:either(?:'s|\s+is|\s+one)?|whichever|any)(?:\s+(?:is\s+)?(?:fine|ok|okay|"
    r"will\s+do|works))?)?\s*[.!]?$", re.IGNORECASE)


def or_else(text: str) -> str | None:
    """Return the other kind a line offers as a choice ("or an orange (, either is
    fine)": "orange"), None when the line is no such choice."""
    match = _OR_ELSE.match(text.strip())
    return match.group("other") if match is not None else None


def kind_of_either(first_word: str, second_word: str, lexicon: Lexicon) -> str | None:
    """Return the narrowest kind two kinds of things are both of, below the top kind of
    things; None when there is none (or a word names no kind)."""
    kinds = [lexicon.sense(w.lower()) for w in (first_word, second_word)]
    if any(k is None or k.is_entity or k.top != "object" for k in kinds):
        return None
    first, second = (k.name for k in kinds if k is not None)
    shared = next((a for a in (first, *lexicon.types.ancestors(first))
                   if lexicon.types.is_a(second, a)), None)
    if shared is None or shared in ("object", lexicon.types.top(first)) or shared == first:
        return None
    return shared
