"""Dropping one part of the task: "actually forget the coke", "cancel the beer, just do
the cup", "forget about James, find Alex", "hmm, forget the cup. Bring me a coke"; and
putting one part first: "no, the pepsi first".

The person names what to drop; the rest of the task goes on (replanned), and a command
said after it is the new task as any new command is. Naming nothing of the task is no
drop ("forget it" cancels all, chatbot/nlu/answers.py). A task that has already reached
its goal has nothing left to change: the robot says what it did and starts nothing
(replanning the rest would undo nothing and could only fetch more of the same).
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, replace

from chatbot.nlu.describe import describe_frame
from kb.frames import Attr, Frame
from kb.lexicon import Lexicon
from kb.snapshot import Entity, KnowledgeSnapshot

_DROP = re.compile(
    r"^(?:(?:actually|no|oh|ok|okay|hmm|um|well|and|so|sorry|wait|please)[\s,]+)*"
    r"(?:forget|cancel|skip|scrap|scratch|drop|never\s*mind|leave\s+out|no\s+need\s+for)"
    r"(?:\s+about)?\s+(?:the\s+|my\s+|that\s+|those\s+|all\s+the\s+)?"
    r"(?P<what>[a-z][a-z' ]*?)(?:\s+(?:part|bit|one|ones|thing))?"
    r"\s*(?:[,.;!]+\s*(?:just\s+)?(?P<rest>.*?))?\s*[.!]?$",
    re.IGNORECASE,
)


_FIRST = re.compile(
    r"^(?:(?:actually|no|oh|ok|okay|wait|sorry|and|but)[\s,]+)*(?:(?:do|bring|get)\s+(?:me\s+)?)?"
    r"(?:the\s+|my\s+)?(?P<what>[a-z][a-z' ]*?)\s+first(?:\s+please)?\s*[.!]?$",
    re.IGNORECASE,
)


def first_of(text: str) -> str | None:
    """Return what a line says to do first ("no, the pepsi first"), or None."""
    match = _FIRST.match(text.strip())
    return match.group("what").strip() if match is not None else None


def put_first(first: tuple[Frame, ...], frames: tuple[Frame, ...]) -> tuple[Frame, ...]:
    """Return the task with ``first`` done before the rest (in order, "then")."""
    rest = tuple(f for f in frames if f not in first)
    ahead = tuple(replace(f, then=False) for f in first)
    if not rest:
        return ahead
    return (*ahead, replace(rest[0], then=True), *rest[1:])


@dataclass(frozen=True)
class Dropping:
    """What to drop (the words said) and what was said after it."""

    what: str
    rest: str


def dropping_of(text: str) -> Dropping | None:
    """Return the part of the task a line drops, or None for any other line."""
    match = _DROP.match(text.strip())
    if match is None or match.group("what").lower() in ("it", "that", "this", "everything"):
        return None
    return Dropping(match.group("what").strip(), (match.group("rest") or "").strip())


def frames_about(
    what: str, frames: tuple[Frame, ...], lexicon: Lexicon, snapshot: KnowledgeSnapshot
) -> tuple[Frame, ...]:
    """Return the frames of the task about ``what``: its thing ("the coke", "the cups")
    or the person it serves or finds ("James")."""
    whose = what.lower().endswith(("'s", "s'"))  # "do Mary's first": hers, or for her
    what = what[:-2] if what.lower().endswith("'s") else what
    sense = lexicon.sense(what) or lexicon.sense(what.rstrip("s'"))
    if sense is None:
        return ()
    name = sense.name

    def about(slot: str | None) -> bool:
        if slot is None:
            return False
        return slot == name or (slot in snapshot.entities and snapshot.is_a(slot, name))

    def owned(frame: Frame) -> bool:
        return whose and any(m.attr is Attr.OWNER and m.value == name for m in frame.modifiers)

    return tuple(f for f in frames if about(f.object) or about(f.goal) or owned(f))


_DONE = {"get": "got", "give": "given", "bring": "brought", "go": "gone", "find": "found",
          "put": "put"}
"""The past participle of each verb a frame is described with (chatbot/nlu/describe.py)."""


def finished_part(task: tuple[Frame, ...], finished: tuple[Frame, ...]) -> bool:
    """Return True if ``task`` is the task that reached its goal last (``finished``), or
    that task said again with more to do after an earlier one ("and then ...")."""
    return bool(finished) and task[-len(finished):] == finished


def done_already(gone: tuple[Frame, ...], entities: Mapping[str, Entity]) -> str:
    """Return what to say to dropping ``gone`` from a task already done: "I've already
    brought you an apple, and I'm not doing anything now, so there's nothing to change."."""
    done = []
    for frame in gone:
        verb, _, rest = describe_frame(frame, entities).partition(" ")
        done.append(f"{_DONE.get(verb, verb)} {rest}".strip())
    said = " and ".join(done)
    return f"I've already {said}, and I'm not doing anything now, so there's nothing to change."
