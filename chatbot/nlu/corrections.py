"""Corrections to the last task: "no, the dining table", "no, the red one", "the other one"."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from chatbot.nlu import answers
from chatbot.nlu.rewrite import rename, with_attributes
from kb.frames import SPEAKER, Frame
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
    for phrase in answers.known_phrases(text, lexicon):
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
