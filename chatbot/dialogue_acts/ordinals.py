"""The task's things named by their place in it: "put the first one on the desk", "the
second one goes to Mary", "and the other one on the bookshelf"; and all of them: "put all
of them on the sofa".

Said while the task has things of different kinds, "the first one" is the thing of its
first part, "the last one" of its last; "the other one", right after one was named so,
is the one not named. Each is said again as the thing's noun, which the rest of the
dialogue reads.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from kb.frames import Action, Attr, Frame
from kb.lexicon import plural_of

_ORDINAL = re.compile(
    r"\bthe\s+(first|second|third|last|other)(?:\s+one\b|(?=\s*(?:$|[,.;!?]|\s(?:to|for|on|in|"
    r"into|onto|then|and|please|too|as)\b)))", re.IGNORECASE)
_PLACE_OF = {"first": 0, "second": 1, "third": 2, "last": -1}


def names_task_things(text: str) -> bool:
    """Return True when the text says "the first one", "all of them" or the like."""
    return bool(_ORDINAL.search(text) or _ALL_OF_THEM.search(text)
                or _COUNT_OF_ORDINAL.search(text))


def with_task_things_named(
    text: str, frames: Sequence[Frame], kinds: dict[str, str], named_last: str | None,
    told: Sequence[str] = (),
) -> str:
    """Return the text with "the first one" and the like said as the task's thing ("the
    cup"), or as the things just told of (``told``: "there's a pen on the table, a
    charger on the bed" ... "get me the first one"); the text itself when neither has
    two kinds of things."""
    things = list(dict.fromkeys(
        kinds.get(f.object, f.object) for f in frames
        if f.object is not None and f.action is not Action.MOVE
    ))
    if len(things) < 2:
        things = [kinds.get(t, t) for t in told]
    if len(things) < 2:
        return text

    def counted(match: re.Match[str]) -> str:  # "two of the first": two apples
        index = _PLACE_OF[match.group("which").lower()]
        if index >= len(things):
            return match.group(0)
        return f"{match.group('count')} {plural_of(things[index].replace('_', ' '))}"

    def named(match: re.Match[str]) -> str:
        which = match.group(1).lower()
        if which == "other":
            rest = [t for t in things if t != named_last]
            return f"the {rest[0].replace('_', ' ')}" if len(rest) == 1 else match.group(0)
        index = _PLACE_OF[which]
        if index >= len(things):
            return match.group(0)
        return f"the {things[index].replace('_', ' ')}"

    text = _ORDINAL.sub(named, _COUNT_OF_ORDINAL.sub(counted, text))
    return _ALL_OF_THEM.sub(lambda _: _all_said(frames, kinds, told), text)


_ALL_OF_THEM = re.compile(
    r"\b(?:all\s+of\s+them|them\s+all|both\s+of\s+them|all\s+(?:of\s+)?those|"
    # "bring me both": "both" with no noun after it
    r"(?<!after\s)(?<!before\s)both(?=\s*(?:$|[,.;!?]|\s(?:to|for|on|in|into|onto|please|here|over|back|then)\b)))",
    re.IGNORECASE,
)
_COUNT_OF_ORDINAL = re.compile(
    r"\b(?P<count>one|two|three|four|five|\d)\s+of\s+the\s+(?P<which>first|second|third|last)"
    r"(?:\s+ones?)?\b", re.IGNORECASE)


def _all_said(frames: Sequence[Frame], kinds: dict[str, str], told: Sequence[str] = ()) -> str:
    """Return the task's things as one phrase ("two cups and two bowls"); the things
    just told of where the task has one kind or none ("the pen and the notebook")."""
    if len({kinds.get(f.object, f.object) for f in frames
            if f.object is not None and f.action is not Action.MOVE}) < 2 and len(told) >= 2:
        return " and ".join(f"the {kinds.get(t, t).replace('_', ' ')}" for t in told)
    said: dict[str, int] = {}
    for frame in frames:
        if frame.object is None or frame.action is Action.MOVE:
            continue
        kind = kinds.get(frame.object, frame.object)
        count = next((int(m.value) for m in frame.modifiers_of(frame.object)
                      if m.attr is Attr.NUMBER), 1)
        said[kind] = said.get(kind, 0) + count
    return " and ".join(
        f"{n} {plural_of(k.replace('_', ' '))}" if n > 1 else f"the {k.replace('_', ' ')}"
        for k, n in said.items()
    )
