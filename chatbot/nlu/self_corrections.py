"""A command corrected within the line: "James wants a bowl. Actually give him two
bowls.", "could you give her the remote. I mean, give Mary the remote".

Read as one command, both sentences are tasks and their things add up (three bowls).
A later sentence that opens with a word of correction says the earlier one again,
better: each part is read on its own (the first names who "him" is), and the later
part's frames take the place of the earlier ones about the same thing or person.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from kb.frames import Action, Frame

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
