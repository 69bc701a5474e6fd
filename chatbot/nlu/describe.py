"""Frames and choices back into English, for confirmations and questions."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from kb.frames import ROBOT, SPEAKER, Action, Attr, Frame
from kb.snapshot import Entity

_VERBS = {
    Action.GET: "get",
    Action.GIVE: "give",
    Action.BRING: "bring",
    Action.MOVE: "go to",
    Action.FIND: "find",
    Action.PUT: "put",
}


def name_phrase(name: str | None, entities: Mapping[str, Entity], frame: Frame | None) -> str:
    """Return "you", "Mary", "the kitchen table" or "two red apples" for a slot value."""
    if name is None:
        return "it"
    if name == SPEAKER:
        return "you"
    if name == ROBOT:
        return "me"
    entity = entities.get(name)
    if entity is not None:
        top_is_person = entity.name and entity.name[:1].isupper()
        return entity.name if top_is_person else f"the {entity.label}"
    words: list[str] = []
    count = 1
    article = "a"
    if frame is not None:
        for modifier in frame.modifiers_of(name):
            if modifier.attr is Attr.NUMBER and isinstance(modifier.value, int):
                count = modifier.value
            elif modifier.attr in (Attr.SIZE, Attr.COLOUR):
                words.append(str(modifier.value))
            elif modifier.attr is Attr.OWNER:
                owner = str(modifier.value)
                article = "your" if owner == SPEAKER else f"{name_phrase(owner, entities, None)}'s"
            elif modifier.attr is Attr.DETERMINER and modifier.value == "definite":
                article = "the" if article == "a" else article
    noun = name.replace("_", " ")
    if count != 1:
        return " ".join([str(count), *words, noun if noun.endswith("s") else noun + "s"])
    phrase = " ".join([*words, noun])
    if article == "a" and phrase[:1] in "aeiou":
        article = "an"
    return f"{article} {phrase}"


def describe_frame(frame: Frame, entities: Mapping[str, Entity]) -> str:
    """Return a frame as an instruction: "bring you a coke from the kitchen"."""
    verb = _VERBS[frame.action]
    thing = name_phrase(frame.object, entities, frame)
    source = f" from {name_phrase(frame.source, entities, frame)}" if frame.source else ""
    goal = name_phrase(frame.goal, entities, frame) if frame.goal else ""
    if frame.action is Action.MOVE:
        return f"go to {goal or 'it'}"
    if frame.action in (Action.BRING, Action.GIVE) and frame.goal:
        if frame.goal == SPEAKER or (frame.goal in entities and entities[frame.goal].name):
            return f"{verb} {goal} {thing}{source}"
        return f"{verb} {thing}{source} to {goal}"
    if frame.action is Action.PUT:
        return f"put {thing}{source} on {goal or 'it'}"
    if frame.action is Action.FIND and frame.source:
        return f"find {thing} in {name_phrase(frame.source, entities, frame)}"
    return f"{verb} {thing}{source}"


def describe_frames(frames: Sequence[Frame], entities: Mapping[str, Entity]) -> str:
    """Return several frames as one sentence part: "go to the kitchen and find Mary"."""
    return or_and_list([describe_frame(f, entities) for f in frames], "and")


def or_and_list(items: Sequence[str], word: str = "or") -> str:
    """Return "a, b or c" (with ``word`` before the last item)."""
    if not items:
        return ""
    if len(items) == 1:
        return items[0]
    return f"{', '.join(items[:-1])} {word} {items[-1]}"


def choice_labels(ids: Sequence[str], entities: Mapping[str, Entity]) -> list[str]:
    """Return "the kitchen table", "Mary" ... for entity ids, in order."""
    return [name_phrase(i, entities, None) for i in ids]
