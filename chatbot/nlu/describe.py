"""Frames and choices back into English, for confirmations and questions."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from asp.run.report import indefinite_article
from kb.facts import Pred
from kb.frames import ROBOT, SPEAKER, Action, Attr, Frame
from kb.snapshot import Entity, KnowledgeSnapshot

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
    if entity is not None and entity.assumed and not entity.name:
        # one the robot was told of or assumed: its minted id ("water_1") is no name
        return f"the {entity.type.replace('_', ' ')}"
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
    if article == "a":
        article = indefinite_article(phrase)
    return f"{article} {phrase}"


def describe_frame(frame: Frame, entities: Mapping[str, Entity]) -> str:
    """Return a frame as an instruction: "bring you a coke from the kitchen"."""
    verb = _VERBS[frame.action]
    thing = name_phrase(frame.object, entities, frame)
    source = f" from {name_phrase(frame.source, entities, frame)}" if frame.source else ""
    goal = name_phrase(frame.goal, entities, frame) if frame.goal else ""
    if frame.action is Action.MOVE:
        return "come to you" if frame.goal == SPEAKER else f"go to {goal or 'it'}"
    if frame.action in (Action.BRING, Action.GIVE) and frame.goal:
        if frame.goal == SPEAKER or (frame.goal in entities and entities[frame.goal].name):
            thing = _own_thing(thing, frame, entities)
            return f"{verb} {goal} {thing}{source}"
        return f"{verb} {thing}{source} to {goal}"
    if frame.action is Action.PUT:
        return f"put {thing}{source} on {goal or 'it'}"
    if frame.action is Action.FIND and frame.source:
        return f"find {thing} in {name_phrase(frame.source, entities, frame)}"
    return f"{verb} {thing}{source}"


_POSSESSIVE = {"female": "her", "male": "his"}


def _own_thing(thing: str, frame: Frame, entities: Mapping[str, Entity]) -> str:
    """ "give Mary her book", not "give Mary Mary's book": a thing of the recipient's
    own is theirs by a pronoun."""
    person = entities.get(frame.goal or "")
    owner = "your" if frame.goal == SPEAKER else (
        f"{person.name}'s" if person is not None and person.name else None)
    if owner is None or not thing.startswith(owner + " "):
        return thing
    pronoun = "your" if frame.goal == SPEAKER else _POSSESSIVE.get(
        person.type if person is not None else "", "their")
    return pronoun + thing[len(owner):]


def describe_frames(frames: Sequence[Frame], entities: Mapping[str, Entity]) -> str:
    """Return several frames as one sentence part: "go to the kitchen and find Mary";
    parts said in order as they were ("go to the kitchen, then come to you")."""
    stages: list[list[str]] = []
    for frame in frames:
        if frame.then or not stages:
            stages.append([])
        stages[-1].append(describe_frame(frame, entities))
    return ", then ".join(or_and_list(stage, "and") for stage in stages)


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


def place_words(place: str, preposition: str, snapshot: KnowledgeSnapshot) -> str:
    """Return "on the fridge in the kitchen" (the room left out where the name says it)."""
    words = f"{preposition} {name_phrase(place, snapshot.entities, None)}"
    rooms = (
        str(f.args[1])
        for f in snapshot.believed_facts()
        if f.pred is Pred.IN_ROOM and f.args[0] == place and not snapshot.is_a(place, "room")
    )
    room = next(rooms, None)
    if room is None:
        return words
    room_words = name_phrase(room, snapshot.entities, None)
    if room_words.removeprefix("the ") in words:
        return words
    return f"{words} in {room_words}"


def looking_text(
    guesses: Sequence[tuple[str, bool, int, str]],
    frames: Sequence[Frame],
    snapshot: KnowledgeSnapshot,
) -> str:
    """Return "I don't know where a pepsi is; I'll look on the fridge in the kitchen first."

    ``guesses`` are (kind or id, is a person, how many, first place) as the plan assumed.
    """
    by_place: dict[tuple[str, str, bool], list[tuple[str, int]]] = {}
    told_rooms = {str(f.args[0]) for f in snapshot.assumed_facts() if f.pred is Pred.IN_ROOM}
    for name, person, count, place in guesses:
        preposition = "near" if person else "in" if snapshot.is_a(place, "room") else "on"
        # told the room, the robot only guesses where in it: it does not say "I don't know"
        key = (place, preposition, name in told_rooms)
        by_place.setdefault(key, []).append((name, count))
    sentences = []
    for (place, preposition, room_told), things in by_place.items():
        subjects = or_and_list(
            [_sought_phrase(name, frames, snapshot) for name, _ in things], "and"
        )
        where = place_words(place, preposition, snapshot)
        if room_told:
            sentences.append(f"I'll look for {subjects} {where} first.")
            continue
        # "two cokes are", "a coke is" (even where two are wanted, one for each)
        counted = subjects.split()[0]
        plural = len(things) > 1 or (things[0][1] > 1 and not subjects.startswith(("a ", "an ")))
        plural = plural or counted.isdigit() and int(counted) > 1  # "where 2 towels are"
        sentences.append(
            f"I don't know where {subjects} {'are' if plural else 'is'}; I'll look {where} first."
        )
    return " ".join(sentences)


def _sought_phrase(name: str, frames: Sequence[Frame], snapshot: KnowledgeSnapshot) -> str:
    """Return how the command named what is sought: "a pepsi", "two apples", "James"."""
    if name in snapshot.entities:
        return name_phrase(name, snapshot.entities, None)
    frame = next((f for f in frames if f.object == name), None)
    return name_phrase(name, snapshot.entities, frame)
