"""Rewriting frames with what the user answered: a slot filled, a name replaced."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from typing import Any

from kb.frames import Attr, Frame, Modifier
from kb.lexicon import colour_of, size_of

SLOTS = ("object", "source", "goal")


def rename(frames: Sequence[Frame], old: str, new: str) -> tuple[Frame, ...]:
    """Return the frames with every slot and modifier naming ``old`` naming ``new``."""
    return tuple(_rename_one(f, old, new) for f in frames)


def _rename_one(frame: Frame, old: str, new: str) -> Frame:
    slots: dict[str, Any] = {s: new for s in SLOTS if getattr(frame, s) == old}
    modifiers = tuple(
        Modifier(
            m.attr,
            new if m.of == old else m.of,
            new if m.attr is Attr.OWNER and m.value == old else m.value,
        )
        for m in frame.modifiers
        if not (m.of == old and m.attr is Attr.DETERMINER and new != old)
    )
    return replace(frame, **slots, modifiers=modifiers)


def fill_slot(
    frames: Sequence[Frame], index: int, slot: str, name: str, extra: Sequence[Modifier] = ()
) -> tuple[Frame, ...]:
    """Return the frames with one frame's slot set to ``name`` (plus modifiers of it)."""
    if slot not in SLOTS or not 0 <= index < len(frames):
        raise ValueError(f"there is no slot {slot!r} in frame {index}")
    out = list(frames)
    frame = out[index]
    old = getattr(frame, slot)
    kept = tuple(m for m in frame.modifiers if old is None or m.of != old)
    changes: dict[str, Any] = {slot: name, "modifiers": (*kept, *extra)}
    out[index] = replace(frame, **changes)
    return tuple(out)


def with_attributes(
    frames: Sequence[Frame], name: str, colour: str | None, size: str | None
) -> tuple[Frame, ...]:
    """Return the frames with the colour/size of ``name`` replaced where given."""
    out = []
    for frame in frames:
        modifiers = [
            m
            for m in frame.modifiers
            if not (
                m.of == name
                and ((m.attr is Attr.COLOUR and colour) or (m.attr is Attr.SIZE and size))
            )
        ]
        if name in (frame.object, frame.source, frame.goal):
            if colour:
                modifiers.append(Modifier(Attr.COLOUR, name, colour))
            if size:
                modifiers.append(Modifier(Attr.SIZE, name, size))
        out.append(replace(frame, modifiers=tuple(modifiers)))
    return tuple(out)


def without_negation(frames: Sequence[Frame]) -> tuple[Frame, ...]:
    """Return the frames that are not negated ("don't bring the beer" drops out)."""
    return tuple(f for f in frames if not is_negated(f))


def is_negated(frame: Frame) -> bool:
    return any(m.attr is Attr.NEGATION and m.value is True for m in frame.modifiers)


def with_quality_chosen(
    frames: Sequence[Frame], index: int, offered: Sequence[str], words: Sequence[str]
) -> tuple[Frame, ...] | None:
    """Return the frames with the one quality of ``offered`` the answer names ("the red
    one" to "the red cup or the blue cup?") set on frame ``index``'s object; None if the
    answer names none or both."""
    said = [w for w in offered if any(_same_quality(w, word) for word in words)]
    if len(said) != 1 or not 0 <= index < len(frames) or frames[index].object is None:
        return None
    frame = frames[index]
    assert frame.object is not None
    chosen = with_attributes([frame], frame.object, colour_of(said[0]), size_of(said[0]))[0]
    return (*frames[:index], chosen, *frames[index + 1 :])


def _same_quality(offered: str, word: str) -> bool:
    colour, size = colour_of(offered), size_of(offered)
    return (colour is not None and colour_of(word) == colour) or (
        size is not None and size_of(word) == size
    )
