"""A correction that names the thing by what sets it apart from the one the task means:
"no, the other one", "sorry, the other one on the shelf", "the one on the desk".

The task's thing is a description ("the blue book"); the correction means another
known thing of its kind: the only other one, the other one at the place said, or the
one at that place. What the robot knows too few or too many of to tell is asked about.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, replace

from asp.goals import GoalError, make_goal
from asp.view import KnowledgeView
from chatbot.nlu.answers import known_phrases
from kb.facts import Pred
from kb.frames import Attr, Frame
from kb.lexicon import Lexicon, verb_action
from kb.snapshot import KnowledgeSnapshot

_OTHER = re.compile(
    r"^(?:(?:no|nope|sorry|oops|actually|wait|not that one|not that)[,.!\s]+)*"
    r"(?:i\s+meant\s+|i\s+mean\s+|it'?s\s+|make\s+it\s+)?the\s+(?P<other>other\s+)?"
    r"(?:one|ones|[a-z]+)(?P<place>\s+(?:on|in|at|from|by|near|next\s+to)\s+.+?)?"
    r"(?:\s*,?\s*please)?[.!]?$",
    re.IGNORECASE,
)
_DESCRIBING = (Attr.COLOUR, Attr.SIZE, Attr.OWNER, Attr.DETERMINER)
_LOCATING = (Pred.IS_PLACED, Pred.IN_ROOM, Pred.IS_NEAR)


@dataclass(frozen=True)
class OtherOne:
    """The task with its thing changed, or the known things to choose among."""

    frames: tuple[Frame, ...] | None
    options: tuple[str, ...] = ()
    index: int = 0
    kind: str = ""


def other_one(
    text: str, frames: Sequence[Frame], lexicon: Lexicon, snapshot: KnowledgeSnapshot
) -> OtherOne | None:
    """Return the task with its thing replaced by the one the line sets apart, or the
    things it may mean; None when the line is no such correction."""
    match = _OTHER.match(text.strip())
    if match is None or not frames:
        return None
    other = bool(match.group("other"))
    place = _place(match.group("place") or "", lexicon)
    if not other and place is None:
        return None  # "the red one" is read as a quality elsewhere
    for index in range(len(frames) - 1, -1, -1):
        meant = _meant(frames[index], snapshot)
        if meant is None:
            continue
        kind, now = meant
        options = [e.id for e in snapshot.of_type(kind) if e.id not in now or not other]
        if place is not None:
            options = [e for e in options if _at(e, place, snapshot)]
            if not other and len(now) == 1 and now <= set(options):
                # "the one on the shelf" of the blue book on the shelf: that one, as said
                return OtherOne(tuple(frames), index=index)
        if len(options) == 1:
            return OtherOne(_with_thing(frames, index, options[0]), index=index)
        return OtherOne(None, tuple(options), index, kind)
    return None


def placed_choice(
    text: str, choices: Sequence[str], lexicon: Lexicon, snapshot: KnowledgeSnapshot
) -> str | None:
    """Return the one choice at the place an answer names ("Which book?" / "the one on
    the desk"), None when the answer names no place or it fits no single choice."""
    match = _OTHER.match(text.strip())
    place = _place(match.group("place") or "", lexicon) if match is not None else None
    if place is None:
        return None
    at = [c for c in choices if _at(c, place, snapshot)]
    return at[0] if len(at) == 1 else None


def _place(said: str, lexicon: Lexicon) -> str | None:
    places = [p for p in known_phrases(said, lexicon) if p.sense.top in ("furniture", "room")]
    return places[0].sense.name if places else None


def _meant(frame: Frame, snapshot: KnowledgeSnapshot) -> tuple[str, set[str]] | None:
    """Return the kind of the frame's thing and the known things its words fit."""
    thing = frame.object
    if thing is None:
        return None
    entity = snapshot.entities.get(thing)
    if entity is not None:
        return (entity.type, {entity.id}) if snapshot.types.top(entity.type) == "object" else None
    if thing not in snapshot.types or snapshot.types.top(thing) != "object":
        return None
    try:
        wanted = make_goal((frame,), snapshot).wanted
    except GoalError:
        return None
    constraints = next((w.constraints for w in wanted if w.type == thing), ())
    facts = snapshot.believed_facts() | snapshot.assumed_facts()
    fitting = {
        e.id for e in snapshot.of_type(thing)
        if all(any(f.pred is pred and f.args == (e.id, value) for f in facts)
               for pred, value in constraints)
    }
    return thing, fitting


def _at(entity: str, place: str, snapshot: KnowledgeSnapshot) -> bool:
    """Return True when the entity is on, near or in ``place`` (an id or a kind)."""
    facts = snapshot.believed_facts() | snapshot.assumed_facts()
    return any(
        f.pred in _LOCATING
        and f.args[0] == entity
        and (str(f.args[1]) == place or snapshot.is_a(str(f.args[1]), place))
        for f in facts
    )


def _with_thing(frames: Sequence[Frame], index: int, entity: str) -> tuple[Frame, ...]:
    frame = frames[index]
    kept = tuple(m for m in frame.modifiers
                 if not (m.of == frame.object and m.attr in _DESCRIBING))
    changed = replace(frame, object=entity, modifiers=kept)
    return (*frames[:index], changed, *frames[index + 1 :])


def _qualities_of(entity: str, view: KnowledgeView) -> set[str]:
    """Return the colours and sizes believed or assumed of a thing."""
    return {str(f.args[1]) for pred in (Pred.COLOUR, Pred.SIZE)
            for f in (*view.believed(pred, entity), *view.assumed(pred, entity))}


_OTHER_IN_A_COMMAND = re.compile(
    r"\bthe\s+other(?:\s+one\b|(?=\s+(?:to|for|on|onto|in|into)\b|\s*[,.!?]|\s*$))",
    re.IGNORECASE)


def names_the_other(text: str) -> bool:
    """Return True when the text says "the other one" or "the other" alone."""
    return _OTHER_IN_A_COMMAND.search(text) is not None


def with_other_thing_named(
    text: str, frames: Sequence[Frame], snapshot: KnowledgeSnapshot
) -> str:
    """Return a command with "the other one" said as the thing it is ("and put the other
    one on the desk" after "just the red one" of the two books on the shelf: the blue
    book; "give the other one to Mary" of two cokes, one brought: another coke); the text
    itself where the task says no such thing, or the line is "the other one" alone."""
    match = _OTHER_IN_A_COMMAND.search(text)
    before = re.findall(r"[a-z]+", text[: match.start()].lower()) if match else []
    if match is None or not (before[:1] == ["and"] or any(verb_action(w) for w in before)):
        return text  # "(no,) the other one": other_one() reads it
    if {"them", "those", "these"} & set(before):
        return text  # "put two of them on the table and bring me the other one": of those
    index = next((i for i in range(len(frames) - 1, -1, -1) if frames[i].object), None)
    if index is None:
        return text
    frame = frames[index]
    assert frame.object is not None
    entity = snapshot.entities.get(frame.object)
    if entity is None:
        if frame.object not in snapshot.types or snapshot.types.top(frame.object) != "object":
            return text
        said = {m.value for m in frame.modifiers_of(frame.object)
                if m.attr in (Attr.COLOUR, Attr.SIZE)}
        if said:  # "just the red one" of the books on the shelf: the other is not red
            # told apart by a quality: the other is one with a quality, not this one's
            view = KnowledgeView(snapshot)
            qualities = {e.id: _qualities_of(e.id, view) for e in snapshot.of_type(frame.object)}
            known = [e for e, had in qualities.items() if had and not said & had]
            return _named_option(text, match, known, frame, snapshot)
        # "a coke": the other one is a second coke
        return text[: match.start()] + f"another {frame.object.replace('_', ' ')}" + text[
            match.end():]
    held = {f.object for f in frames}
    options = [e.id for e in snapshot.of_type(entity.type) if e.id not in held]
    return _named_option(text, match, options, frame, snapshot)


def _named_option(
    text: str, match: re.Match[str], options: Sequence[str], frame: Frame,
    snapshot: KnowledgeSnapshot,
) -> str:
    """Return the text with the one option left named, where one is left once those
    the frame's source and qualities set apart are taken out."""
    if frame.source is not None:  # "both books from the shelf": the other of those
        options = [e for e in options if _at(e, frame.source, snapshot)]
    if len(options) != 1:
        return text
    return text[: match.start()] + KnowledgeView(snapshot).label(options[0]) + text[match.end():]
