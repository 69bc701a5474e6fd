"""A verb said once for two deliveries ("give her the green apple and him a towel"): the
verb is said again before the second ("... and give him a towel").

The models read the second recipient as the object of nothing ("him a towel"), so the
robot heard "take him"; said in full, each delivery is a clause of its own.
"""

from __future__ import annotations

import re

_HANDING = r"give|bring|hand|pass|take|get|fetch|grab"
_WHOM = r"him|her|them|me|us|(?-i:[A-Z][a-z]+)"  # a pronoun, or a name as names are typed
_THING_START = r"(?:a|an|the|some|one|two|three|four|five|my|his|her|their|your|\d+)\b"
_GAPPED = re.compile(
    rf"\b(?P<verb>{_HANDING})\s+(?P<first>[\w']+\s+{_THING_START}[^,.;!?]*?)"
    rf"\s+and\s+(?P<second>(?:{_WHOM})\s+{_THING_START})",
    re.IGNORECASE,
)


def with_verbs_said_again(text: str) -> str:
    """Return the text with a handing verb said again after "and" where it was left
    out between a second recipient and thing; the text itself otherwise."""
    return _GAPPED.sub(
        lambda m: f"{m.group('verb')} {m.group('first')} and {m.group('verb').lower()} "
                  f"{m.group('second')}",
        text,
    )
