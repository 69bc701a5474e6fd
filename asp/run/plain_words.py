"""The robot's own words for what it says: ids out, names and "the kitchen table" in.

The simulator (or a real robot) reports a step in its terms ("lisa_1 is not near
guest_bed"); the person hears "Lisa is not near the guest bed". Every id the KB knows
becomes its label (a person's name, "the" and the thing's words otherwise); an "the"
already before it is not doubled, and the robot speaks of itself as "I". What is not an
id of the KB stays as it is.
"""

from __future__ import annotations

import re

from asp.run.report import Labels
from kb.frames import ROBOT
from kb.snapshot import KnowledgeSnapshot

_ROBOT_IS = re.compile(r"\b[Tt]he robot is\b")
_ID = re.compile(r"(?P<the>\bthe\s+)?'?(?P<id>\b[a-z][a-z0-9_]*\b)'?")


def in_plain_words(text: str, snapshot: KnowledgeSnapshot) -> str:
    """Return ``text`` with the KB ids in it as the words the person knows them by."""
    if not text:
        return text
    labels = Labels(snapshot)  # as every other line names it: the only pepsi is "the pepsi"

    def label(match: re.Match[str]) -> str:
        entity_id = match.group("id")
        if entity_id == ROBOT or entity_id not in snapshot.entities:
            return match.group(0)
        words = labels(entity_id)
        if match.group("the") and words.startswith("the "):
            return words
        return (match.group("the") or "") + words

    # the robot says what it does itself: "the robot is not next to Mary" -> "I am ..."
    said = _ID.sub(label, text)
    return _ROBOT_IS.sub("I am", said)
