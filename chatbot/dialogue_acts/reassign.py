"""A part of the task given to someone else by naming its thing: "the apple goes to Alex",
"the coke is for Mary", "the blue one's for James".

The thing is one the task already brings or gives; the person said gets it instead of
whoever the task had it for. The rest of the task stays as it was.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import replace

from chatbot.nlu.answers import known_phrases
from chatbot.nlu.coref import Discourse, Role
from chatbot.nlu.mentions import Mention, MentionKind
from kb.frames import SPEAKER, Action, Frame
from kb.lexicon import Lexicon

_GOES_TO = re.compile(
    r"^(?:(?:no|wait|sorry|actually|oh|and|but|ok|okay)[,\s]+)*"
    r"(?P<thing>(?:the|that|this|my|your)\s+[a-z' ]+?)\s+"
    r"(?:goes|go|is|'s|are|should\s+go|needs\s+to\s+go)\s+(?:to|for)\s+(?P<who>[a-z]+)"
    r"(?:\s+instead)?[.!]?$",
    re.IGNORECASE,
)
_HANDED = frozenset({Action.BRING, Action.GIVE})


def reassigns(text: str) -> bool:
    """Return True for a line said like "the apple goes to Alex"."""
    return _GOES_TO.match(text.strip()) is not None


def reassigned(
    text: str, frames: Sequence[Frame], lexicon: Lexicon, discourse: Discourse
) -> tuple[Frame, ...] | None:
    """Return the task with the thing said given to the person said; None when the line
    is no such change or names no thing of the task."""
    match = _GOES_TO.match(text.strip())
    if match is None or not frames:
        return None
    person = _person(match.group("who"), lexicon, discourse)
    things = [p.sense.name for p in known_phrases(match.group("thing"), lexicon)
              if p.sense.top == "object"]
    if person is None or len(things) != 1:
        return None
    for index in range(len(frames) - 1, -1, -1):
        frame = frames[index]
        if frame.action in _HANDED and frame.object == things[0]:
            changed = replace(frame, action=Action.BRING, goal=person)
            return (*frames[:index], changed, *frames[index + 1 :])
    return None


def _person(word: str, lexicon: Lexicon, discourse: Discourse) -> str | None:
    lower = word.lower()
    if lower in ("me", "myself"):
        return SPEAKER
    if lower in ("him", "her", "them"):
        found = discourse.resolve(Mention(MentionKind.PRONOUN, lower, 0, 0), Role.PERSON)
        return found.name if found is not None else None
    sense = lexicon.sense(lower)
    return sense.name if sense is not None and sense.top == "human" else None
