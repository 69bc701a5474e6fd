"""Corrections to the last task: "no, the dining table", "no, the red one", "the other one"."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

from chatbot.nlu import answers
from chatbot.nlu.rewrite import rename, with_attributes
from kb.frames import SPEAKER, Attr, Frame, Modifier
from kb.lexicon import Lexicon


@dataclass(frozen=True)
class Correction:
    """What a correction changes: new frames, a narrower choice, or why it cannot."""

    frames: tuple[Frame, ...] | None = None
    chosen: str | None = None
    """The choice now made, for a later "the other one"."""
    remaining: tuple[str, ...] = ()
    """Choices still open after "the other one" when more than one is left."""
    refused: str | None = None


def correct(
    text: str,
    frames: Sequence[Frame],
    lexicon: Lexicon,
    last_choice: tuple[str, tuple[str, ...]] | None,
) -> Correction | None:
    """Return the correction a reply makes to ``frames``; None if it corrects nothing."""
    colour, size, other = answers.adjectives_only(text)
    if other and last_choice is not None:
        chosen, choices = last_choice
        rest = tuple(c for c in choices if c != chosen)
        if len(rest) == 1:
            return Correction(rename(frames, chosen, rest[0]), chosen=rest[0])
        return Correction(chosen=chosen, remaining=rest)
    phrases = answers.known_phrases(text, lexicon)
    theirs = _their_part(phrases, frames)
    if theirs is not None:
        return Correction(theirs)
    for phrase in phrases:
        sense = phrase.sense
        for frame in frames:
            for slot in ("object", "source", "goal"):
                old = getattr(frame, slot)
                if old is None or old == SPEAKER or lexicon.top_of(old) != sense.top:
                    continue
                if phrase.other and old == sense.name:
                    return Correction(
                        refused=f"I can't tell the {old.replace('_', ' ')}s apart like that: "
                        "tell me its colour, its size or where it is."
                    )
                fixed = rename(frames, old, sense.name)
                return Correction(with_attributes(fixed, sense.name, phrase.colour, phrase.size))
    things = [f.object for f in frames if f.object and lexicon.top_of(f.object) == "object"]
    if things and (colour or size):
        return Correction(with_attributes(frames, things[0], colour, size))
    return None


def _their_part(
    phrases: Sequence[answers.Phrase], frames: Sequence[Frame]
) -> tuple[Frame, ...] | None:
    """Return the task with the thing for a person it names changed ("actually Alex
    doesn't do fizzy stuff, give him a water": Alex's coke is a water, Mary's stays);
    None unless the words name one person the task brings something, and a thing."""
    people = {p.sense.name for p in phrases if p.sense.top == "human"
              and any(f.goal == p.sense.name and f.object for f in frames)}
    things = [p for p in phrases if p.sense.top == "object"]
    if len(people) != 1 or not things:
        return None
    # "Alex doesn't want the coke, give him a pepsi": the thing said last is theirs now
    person, thing = people.pop(), things[-1]
    new = thing.sense.name
    if any(f.goal == person and f.object == new for f in frames):
        return None  # the thing they get already: nothing of theirs to change
    out = []
    for frame in frames:
        if frame.goal != person or frame.object is None:
            out.append(frame)
            continue
        kept = tuple(m for m in frame.modifiers if m.of != frame.object)
        said = [Modifier(Attr.DETERMINER, new, "indefinite")]
        if thing.number is not None and thing.number > 1:
            said = [Modifier(Attr.NUMBER, new, thing.number)]
        said += [Modifier(attr, new, value) for attr, value in
                 ((Attr.COLOUR, thing.colour), (Attr.SIZE, thing.size)) if value]
        out.append(replace(frame, object=new, modifiers=(*kept, *said)))
    return tuple(out)
