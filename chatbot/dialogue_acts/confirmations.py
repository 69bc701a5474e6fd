"""Confirmations of the task as it stands: "yeah just the coke", "yep, that one", "yes
just one each", "yes, James first, then me".

Said after the robot read a correction back, these agree with it: they name nothing
the task does not have and ask for no act, so the task stays as it is (read as an
edit, "James first, then me" would add the coke a second time).
"""

from __future__ import annotations

from chatbot.dialogue_acts.remarks import Shape, pieces_of, words_of
from chatbot.nlu.answers import known_phrases
from kb.frames import SPEAKER, Frame
from kb.lexicon import Lexicon, number_value
from kb.snapshot import KnowledgeSnapshot

_AGREEING = frozenset({"yes", "yeah", "yep", "yup", "yea", "right", "exactly", "correct",
                       "sure", "ok", "okay", "indeed", "precisely", "aye"})
_SPEAKER_WORDS = frozenset({"me", "i", "myself", "mine", "my"})
_NOT_COUNTS = frozenset({"a", "an", "one", "ones"})
"""Number words that count nothing here ("yep, that one")."""


def confirms(
    text: str, task: tuple[Frame, ...], lexicon: Lexicon, snapshot: KnowledgeSnapshot
) -> bool:
    """Return True for an agreement that names only what ``task`` has and asks nothing."""
    words = words_of(text)
    if len(words) < 2 or words[0] not in _AGREEING or not task:
        return False
    rest = text.split(None, 1)[1] if " " in text.strip() else ""
    if any(p.shape is Shape.COMMAND for p in pieces_of(rest, lexicon)):
        return False
    named = {slot for f in task for slot in (f.object, f.goal, f.source) if slot}
    kinds = {snapshot.entities[n].type for n in named if n in snapshot.entities}
    if _SPEAKER_WORDS & set(words) and SPEAKER not in named:
        return False
    if "each" in words or any(number_value([w]) is not None for w in words if w not in _NOT_COUNTS):
        return False  # "yes just one each", "yes, two": a count is an edit, not a yes
    return all(p.sense.name in named | kinds for p in known_phrases(rest, lexicon))
