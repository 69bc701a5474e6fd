"""A choice of kinds left to the robot: "an apple or an orange, either's fine".

One thing is asked for, of whichever kind the robot finds; the planner takes a kind, so
the choice is read as the narrowest kind both are of ("a fruit"). Kinds with nothing
narrower than "object" in common ("a coke or a book") are left as said.
"""

from __future__ import annotations

import re

from kb.lexicon import Lexicon

_EITHER = re.compile(
    r"\b(?P<article>a|an|one|some)\s+(?P<first>[a-z]+)\s*,?\s+or\s+(?:a|an|some)\s+"
    r"(?P<second>[a-z]+)\b(?P<fine>\s*,?\s*(?:either(?:'s|\s+is|\s+one)?|whichever|any)"
    r"(?:\s+(?:is\s+)?(?:fine|ok|okay|will\s+do|works))?)?",
    re.IGNORECASE)


def with_either_kind(text: str, lexicon: Lexicon) -> str:
    """Return the text with "an apple or an orange" said as "a fruit", where both kinds
    are things of one narrower kind."""
    return _EITHER.sub(lambda match: _common_kind(match, lexicon), text)


def _common_kind(match: re.Match[str], lexicon: Lexicon) -> str:
    kinds = [lexicon.sense(match.group(g).lower()) for g in ("first", "second")]
    if any(k is None or k.is_entity or k.top != "object" for k in kinds):
        return match.group(0)
    first, second = (k.name for k in kinds if k is not None)
    shared = next((a for a in (first, *lexicon.types.ancestors(first))
                   if lexicon.types.is_a(second, a)), None)
    if shared is None or shared in ("object", lexicon.types.top(first)) or shared == first:
        return match.group(0)
    word = shared.replace("_", " ")
    return f"{'an' if word[0] in 'aeiou' else 'a'} {word}"
