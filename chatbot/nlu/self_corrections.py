"""A command corrected within the line: "James wants a bowl. Actually give him two
bowls.", "could you give her the remote. I mean, give Mary the remote".

Read as one command, both sentences are tasks and their things add up (three bowls).
A later sentence that opens with a word of correction says the earlier one again,
better: each part is read on its own (the first names who "him" is), and the later
part's frames take the place of the earlier ones about the same thing or person.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import replace

from chatbot.nlu.rewrite import rename
from kb.frames import Action, Attr, Frame, Modifier
from kb.lexicon import Lexicon, Sense, number_value, singulars_of, verb_action

# a sentence that opens with a correction: "Actually ...", "No, ...", "I mean ..."
_CORRECTION_START = re.compile(
    r"(?:(?<=[.!?])|(?<=[.!?]\s)|^)\s*(?:(?:actually|no|sorry|wait|i\s+mean|i\s+meant|"
    r"or\s+rather|rather|correction|scratch\s+that|make\s+that)\b[\s,:]*)+", re.IGNORECASE)
_SENTENCE_END = re.compile(r"(?<=[.!?])\s+")
_ADDING = re.compile(r"\b(?:too|as\s+well|also|another|more)\b", re.IGNORECASE)


def corrected_apart(text: str) -> tuple[str, str] | None:
    """Return the text before a sentence that corrects it and that sentence without its
    word of correction; None where no later sentence opens with one."""
    sentences = _SENTENCE_END.split(text.strip())
    for index in range(1, len(sentences)):
        match = _CORRECTION_START.match(sentences[index])
        if match is None:
            continue
        rest = sentences[index][match.end():].strip()
        before = " ".join(sentences[:index]).strip()
        if _ADDING.search(rest):
            continue  # "Actually give James one too": more of the task, not a correction
        if rest and before:
            return before, " ".join([rest, *sentences[index + 1 :]])
    return None


def has_action_verb(text: str) -> bool:
    """Return True if a word of the text is a verb of the robot's actions."""
    return any(verb_action(w) is not None for w in re.findall(r"[a-z]+", text.lower()))


_DELIVERIES = (Action.GIVE, Action.BRING)


def frames_corrected(earlier: Sequence[Frame], later: Sequence[Frame]) -> tuple[Frame, ...]:
    """Return the earlier frames that no later frame says again, then the later ones.

    A later frame says an earlier one again when both do the same kind of thing (a
    delivery, or the same action) with the same thing or for the same person."""
    kept = [f for f in earlier if not any(_same_task(f, g) for g in later)]
    return (*kept, *later)


def _same_task(earlier: Frame, later: Frame) -> bool:
    alike = earlier.action == later.action or (
        earlier.action in _DELIVERIES and later.action in _DELIVERIES
    )
    if not alike:
        return False
    same_thing = earlier.object is not None and earlier.object == later.object
    same_end = earlier.goal is not None and earlier.goal == later.goal
    return same_thing or same_end


_ARTICLES = frozenset({"the", "a", "an", "my", "some"})


def slot_corrected(
    frames: Sequence[Frame], said: str, lexicon: Lexicon
) -> tuple[Frame, ...] | None:
    """Return the frames with the one slot the words name said anew ("take an apple to
    James. Sorry, I mean Alex": to Alex; "... on the table. I mean the dining table";
    "give Mary a cup. No, two cups"); None where the words name no such slot."""
    words = [w for w in re.findall(r"[a-z']+", said.lower()) if w not in _ARTICLES]
    number = number_value(words[:1]) if words else None
    if number is not None:
        words = words[1:]
    sense = _sense_of(words, lexicon)
    if sense is None:
        return None
    if sense.top == "human":
        return _renamed(frames, "goal", sense.name, lambda top: top == "human", lexicon)
    if sense.top in ("furniture", "room"):
        return _renamed(frames, "goal", sense.name, lambda top: top in ("furniture", "room"),
                        lexicon)
    if sense.top == "object" and not sense.is_entity:
        return _recounted(frames, sense.name, number)
    return None


def _sense_of(words: list[str], lexicon: Lexicon) -> Sense | None:
    phrase = " ".join(words)
    for form in (phrase, *singulars_of(phrase)):
        sense = lexicon.sense(form)
        if sense is not None:
            return sense
    return None


def _renamed(
    frames: Sequence[Frame], slot: str, name: str, fits: Callable[[str | None], bool],
    lexicon: Lexicon,
) -> tuple[Frame, ...] | None:
    """Return the frames with the one value of ``slot`` that fits said as ``name``."""
    said = {getattr(f, slot) for f in frames if getattr(f, slot) is not None
            and fits(lexicon.top_of(getattr(f, slot)))}
    if len(said) != 1:
        return None
    old = said.pop()
    assert old is not None
    return rename(frames, old, name)


def _recounted(frames: Sequence[Frame], kind: str, number: int | None) -> tuple[Frame, ...] | None:
    """Return the frames with the one thing of ``kind`` counted ``number`` ("no, two cups")."""
    alike = [f for f in frames if f.object == kind]
    if len(alike) != 1 or number is None:
        return None
    frame = alike[0]
    kept = tuple(m for m in frame.modifiers if not (m.of == kind and m.attr in _COUNTS))
    counted = (Modifier(Attr.NUMBER, kind, number),) if number > 1 else (
        Modifier(Attr.DETERMINER, kind, "indefinite"),)
    return tuple(replace(f, modifiers=(*kept, *counted)) if f is frame else f for f in frames)


_COUNTS = (Attr.NUMBER, Attr.DETERMINER)
