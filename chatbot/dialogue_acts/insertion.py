"""Where in the task a command goes: before one step ("before coming back, put a cup on
the dining table"), or in place of the part about the same thing ("put the blue one on
the desk instead" keeps the rest of the task).

The clause after "before" names a step the task has by its verb (and perhaps what it
is about); the command is done before that step, after the steps before it.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, replace

from chatbot.dialogue_acts.fragments import adds_to_task
from chatbot.dialogue_acts.interruptions import says_instead, without_instead
from chatbot.nlu.answers import words_of
from chatbot.nlu.checks import (
    extends_task,
    first_lead,
    go_on_lead,
    says_then_first,
    without_lead,
)
from chatbot.nlu.sequence import YOU
from kb.frames import SPEAKER, Action, Attr, Frame
from kb.lexicon import verb_action

_BEFORE = re.compile(
    r"^(?:(?:wait|oh|ok|okay|and|but|actually|also|so)[,\s]+)*before\s+(?:you\s+|u\s+)?"
    r"(?P<clause>.+)$",
    re.IGNORECASE,
)
_RETURNING = frozenset({"back", "here", "home"})


@dataclass(frozen=True)
class Placement:
    """Where a command goes in the task, by the words around it, and the command."""

    text: str
    """The command to read, without the words that place it."""
    step: BeforeStep | None = None
    first: bool = False
    """Before the task: "but first ..."."""
    instead: bool = False
    """In place of the part about the same thing: "... instead"."""
    extends: bool = False
    """More of the task: "and ...", "then ...", "... too"."""
    ordered: bool = False
    """After the task: "then ...", "after you bring it to me, ..."."""


def placement_of(text: str, has_task: bool) -> Placement:
    """Return where a command goes in the task and the command without those words."""
    instead = says_instead(text)
    text = without_instead(text)
    step = before_step(text) if has_task else None
    if step is not None:
        text = step.command  # "before coming back, put a cup on the table"
    first = first_lead(text)
    if first and len(first) < len(words_of(text)):
        text = without_lead(text, first)  # "but first, ...": read without it
    extends = extends_task(text) or adds_to_task(text)
    ordered = says_then_first(text)
    lead = go_on_lead(text)
    if extends and any(w in YOU for w in lead):
        # "after you bring it to me, ...", "while you're there, ...": when, no new step
        text = without_lead(text, lead)
    return Placement(text, step, bool(first), instead, extends, ordered)


@dataclass(frozen=True)
class BeforeStep:
    """ "before coming back, put a cup ...": the step's action and the command."""

    action: Action
    back: bool
    """The step comes back to the speaker ("before coming back")."""
    command: str


def before_step(text: str) -> BeforeStep | None:
    """Return the step a line's command is to come before, or None."""
    match = _BEFORE.match(text.strip())
    if match is None:
        return None
    words = match.group("clause").split()
    if not words:
        return None
    action = verb_action(_base(words[0].lower()))
    if action is None:
        return None
    clause, command = _split(words)
    if not command:
        return None
    back = any(w.lower().strip(",") in _RETURNING for w in clause)
    return BeforeStep(action, back, " ".join(command))


def _split(words: list[str]) -> tuple[list[str], list[str]]:
    """Return the "before" clause and the command: cut at a comma, else at the first
    later word that is a verb of a task ("coming back put a cup ...")."""
    for index, word in enumerate(words):
        if word.endswith(","):
            return words[: index + 1], words[index + 1 :]
    for index in range(1, len(words)):
        if verb_action(words[index].lower()) is not None:
            return words[:index], words[index:]
    return words, []


def _base(word: str) -> str:
    """Return the base form of a verb said with -ing ("coming" -> come)."""
    word = word.strip(",")
    if not word.endswith("ing") or len(word) < 5:
        return word
    stem = word[:-3]
    for base in (stem, stem + "e", stem[:-1]):
        if verb_action(base) is not None:
            return base
    return stem


def inserted(
    task: Sequence[Frame], new: Sequence[Frame], step: BeforeStep
) -> tuple[Frame, ...] | None:
    """Return the task with the new frames just before the step named; None when the
    task has no such step."""
    for index in range(len(task) - 1, -1, -1):
        frame = task[index]
        if frame.action is not step.action and not (
            step.action in (Action.GIVE, Action.BRING)
            and frame.action in (Action.GIVE, Action.BRING)
        ):
            continue
        if step.back and frame.goal != SPEAKER:
            continue
        before = [replace(f, then=frame.then if i == 0 else f.then) for i, f in enumerate(new)]
        return (*task[:index], *before, replace(frame, then=True), *task[index + 1 :])
    return None


_QUALITIES = (Attr.COLOUR, Attr.SIZE, Attr.OWNER)


def swapped_in(task: Sequence[Frame], new: Sequence[Frame]) -> tuple[Frame, ...] | None:
    """Return the task with each new frame in place of the frame about the same thing
    ("put the blue one on the desk instead"); None when a new frame is about nothing
    the task has (then the command replaces the whole task)."""
    out = list(task)
    for frame in new:
        index = next((i for i, old in enumerate(out) if _same_thing(old, frame)), None)
        if index is None:
            index = _only_part_for(out, frame)
        if index is None:
            return None
        out[index] = replace(frame, then=out[index].then)
    return tuple(out)


def _only_part_for(task: Sequence[Frame], new: Frame) -> int | None:
    """Return the one part of the task that brings a thing to whom the new frame does
    ("bring her an orange instead" of "... then bring Mary an apple, then ..."); None
    where no part, or several, do."""
    if new.object is None or new.goal is None:
        return None
    parts = [i for i, old in enumerate(task)
             if old.object is not None and old.goal == new.goal and old.action == new.action]
    return parts[0] if len(parts) == 1 else None


def _same_thing(old: Frame, new: Frame) -> bool:
    if old.object is None or old.object != new.object:
        return False
    said = {(m.attr, m.value) for m in new.modifiers_of(new.object) if m.attr in _QUALITIES}
    had = {(m.attr, m.value) for m in old.modifiers_of(old.object) if m.attr in _QUALITIES}
    attrs = {a for a, _ in said} & {a for a, _ in had}
    return all((a, v) in had for a, v in said if a in attrs)
