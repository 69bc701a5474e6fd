"""Part of the task's things sent elsewhere: "actually give one of them to Alex".

After "take two oranges to Mary", "give one of them to Alex" is no new task of its own:
"them" are the oranges asked for, and one of the two goes to Alex instead, so Mary
gets one and Alex one. Read as a command it would send both to Alex.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import replace

from chatbot.nlu.coref import Discourse, Role
from chatbot.nlu.mentions import Mention, MentionKind
from kb.frames import SPEAKER, Action, Attr, Frame, Modifier
from kb.lexicon import Lexicon, number_value

_PART = re.compile(
    r"^(?:(?:actually|and|oh|so|then|now|ok|okay|no|but|just|please)[\s,]+)*"
    r"(?:give|bring|take|hand|send)\s+(?P<count>\w+)\s+of\s+(?:them|those|these)\s+"
    r"(?:to|for)\s+(?P<whom>[\w']+)(?:\s+(?:instead|please|then|actually))*\s*[.!]?$",
    re.IGNORECASE,
)
_DELIVERIES = (Action.BRING, Action.GIVE, Action.PUT)
_PRONOUNS = frozenset({"him", "her"})


def part_sent_elsewhere(
    text: str, task: Sequence[Frame], lexicon: Lexicon, discourse: Discourse
) -> tuple[Frame, ...] | None:
    """Return the task with part of its things sent to the person said ("give one of
    them to Alex" after "two oranges to Mary": one to Mary, one to Alex); None when
    the line says no such thing or the task has no delivery of more than that many."""
    said = _PART.match(text.strip())
    if said is None:
        return None
    count = number_value([said["count"].lower()])
    whom = _person(said["whom"].lower(), lexicon, discourse)
    if count is None or count < 1 or whom is None:
        return None
    for index in range(len(task) - 1, -1, -1):
        frame = task[index]
        if frame.action not in _DELIVERIES or frame.object is None or frame.goal == whom:
            continue
        held = _count(frame)
        if held <= count:
            return None  # "one of them" of one thing is all of it: a command says that
        kept = _counted(frame, held - count)
        sent = replace(_counted(frame, count), action=Action.BRING, goal=whom)
        return (*task[:index], kept, sent, *task[index + 1 :])
    return None


def _person(word: str, lexicon: Lexicon, discourse: Discourse) -> str | None:
    if word in ("me", "myself"):
        return SPEAKER
    if word in _PRONOUNS:
        found = discourse.resolve(Mention(MentionKind.PRONOUN, word, 0, 1), Role.PERSON)
        return found.name if found is not None else None
    sense = lexicon.sense(word)
    return sense.name if sense is not None and sense.top == "human" else None


def _count(frame: Frame) -> int:
    numbers = [m.value for m in frame.modifiers
               if m.of == frame.object and m.attr is Attr.NUMBER]
    return int(numbers[0]) if numbers else 1


def _counted(frame: Frame, count: int) -> Frame:
    """Return the frame with ``count`` of its thing ("an orange" for one)."""
    thing = frame.object
    assert thing is not None
    kept = tuple(m for m in frame.modifiers
                 if not (m.of == thing and m.attr in (Attr.NUMBER, Attr.DETERMINER)))
    said = (Modifier(Attr.NUMBER, thing, count) if count > 1
            else Modifier(Attr.DETERMINER, thing, "indefinite"))
    return replace(frame, modifiers=(*kept, said))
