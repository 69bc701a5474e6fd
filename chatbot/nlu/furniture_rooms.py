"""A kind of furniture said with its room: "the table in the living room" is the one
table of that room, named as the house names it ("the living room table").

Said apart, the room reads as a second place ("put the remote on the table in the
living room": on the table, or in the living room?) or not at all ("which table?").
The house's own names of furniture often are the room's name and the kind's ("kitchen
table", "living room table", "guest bed"); where one of them names a piece of
furniture, the phrase is read as that name before parsing. The lexicon decides, so a
house with other names is left as typed.
"""

from __future__ import annotations

import re

from kb.lexicon import Lexicon, Sense, phrase_of

_KIND_IN_ROOM = re.compile(
    r"\b(?P<det>the|a|an|that|this)\s+(?P<kind>[a-z]+(?:\s+[a-z]+)?)\s+"
    r"(?:(?:that|which)\s+(?:is|'s)\s+|that's\s+)?(?:in|inside|of)\s+the\s+"
    r"(?P<room>[a-z]+(?:\s+[a-z]+){0,2})",
    re.IGNORECASE,
)


# "the table next to the sofa", "the shelf by the desk": the one of that room
_KIND_BESIDE = re.compile(
    r"\b(?P<det>the|a|an|that|this)\s+(?P<kind>[a-z]+(?:\s+[a-z]+)?)\s+(?:(?:that|which)\s+"
    r"(?:is|'s)\s+|that's\s+)?(?:next\s+to|by|beside|near|in\s+front\s+of|opposite|behind|"
    r"across\s+from|close\s+to)\s+the\s+(?P<other>[a-z]+(?:\s+[a-z]+){0,2})",
    re.IGNORECASE,
)


# "take it to the guest room and put it on the bed there": the bed of the room said
_KIND_THERE = re.compile(
    r"\b(?P<det>the)\s+(?P<kind>[a-z]+(?:\s+[a-z]+)?)\s+(?:in\s+)?there\b", re.IGNORECASE)


def with_furniture_named(text: str, lexicon: Lexicon, last_room: str | None = None) -> str:
    """Return ``text`` with "the <kind> in the <room>" (or "next to the <furniture>", or
    "there" after a room said before: in the line, else ``last_room``) as the house's name
    for the one piece of furniture of that kind there, where the lexicon knows such a name."""
    text = _KIND_THERE.sub(lambda match: _named_there(match, lexicon, last_room), text)
    text = _KIND_IN_ROOM.sub(lambda match: _named(match, lexicon), text)
    return _KIND_BESIDE.sub(lambda match: _named_beside(match, lexicon), text)


def _named_there(match: re.Match[str], lexicon: Lexicon, last_room: str | None) -> str:
    """Return "the guest bed" for "the bed there" after "the guest room" in the line (or
    spoken of last)."""
    kind = _furniture_kind(match.group("kind"), lexicon)
    room = _last_room_before(match.string[: match.start()], lexicon)
    if room is None and last_room is not None:
        room = (phrase_of(last_room), last_room)
    if kind is None or room is None:
        return match.group(0)
    said, room_id = room
    name = _furniture_of_room(kind, said, room_id, lexicon)
    return f"{match.group('det')} {name}" if name is not None else match.group(0)


def _last_room_before(text: str, lexicon: Lexicon) -> tuple[str, str] | None:
    """Return the last room named in ``text`` (as said, and its id), if any."""
    words = re.findall(r"[a-z]+", text.lower())
    for end in range(len(words), 0, -1):
        for length in (3, 2, 1):
            said = " ".join(words[max(0, end - length) : end])
            sense = lexicon.sense(said)
            if sense is not None and sense.is_entity and sense.top == "room":
                return said, sense.name
    return None


def _named_beside(match: re.Match[str], lexicon: Lexicon) -> str:
    """Return "the living room table" for "the table next to the sofa": the piece of
    that kind in the room of the furniture said, where the house names one."""
    kind = _furniture_kind(match.group("kind"), lexicon)
    found = _entity_at_start(match.group("other"), "furniture", lexicon)
    if kind is None or found is None:
        return match.group(0)
    sense, rest = found
    room_id = lexicon.rooms.get(sense.name)
    if room_id is None:
        return match.group(0)
    name = _furniture_of_room(kind, phrase_of(room_id), room_id, lexicon)
    if name is None or lexicon.sense(name) == sense:
        return match.group(0)
    return f"{match.group('det')} {name}" + (f" {rest}" if rest else "")


def _named(match: re.Match[str], lexicon: Lexicon) -> str:
    kind = _furniture_kind(match.group("kind"), lexicon)
    found = _entity_at_start(match.group("room"), "room", lexicon)
    if kind is None or found is None:
        return match.group(0)
    sense, rest = found
    room = match.group("room")[: len(match.group("room")) - len(rest)].strip()
    name = _furniture_of_room(kind, room, sense.name, lexicon)
    if name is None and " " in kind:
        # "the coffee table in the living room": the room's piece of the head kind
        name = _furniture_of_room(kind.split()[-1], room, sense.name, lexicon)
    if name is None:
        return match.group(0)
    return f"{match.group('det')} {name}" + (f" {rest}" if rest else "")


def _entity_at_start(words: str, top: str, lexicon: Lexicon) -> tuple[Sense, str] | None:
    """Return the longest run of words at the start naming an entity of ``top`` (a room,
    a piece of furniture), and the words after it."""
    said = words.split()
    for length in range(len(said), 0, -1):
        sense = lexicon.sense(" ".join(said[:length]))
        if sense is not None and sense.is_entity and sense.top == top:
            return sense, " ".join(said[length:])
    return None


def _furniture_kind(words: str, lexicon: Lexicon) -> str | None:
    """Return the kind said ("table", "book shelf") if it is a kind of furniture."""
    for start in range(len(words.split())):
        kind = " ".join(words.split()[start:])
        sense = lexicon.sense(kind)
        # "bed" names the bedroom's bed and the kind: the kind is meant before a room
        is_kind = sense is not None and (not sense.is_entity or kind.lower() in lexicon.type_words)
        if sense is not None and is_kind and sense.top == "furniture":
            return kind
    return None


def _furniture_of_room(kind: str, room: str, room_id: str, lexicon: Lexicon) -> str | None:
    """Return the house's name of the <kind> of a room ("living room table"), if any."""
    room_names = dict.fromkeys((room, phrase_of(room_id), phrase_of(room_id).split()[0]))
    for room_name in room_names:
        name = f"{room_name} {kind}"
        sense = lexicon.sense(name)
        if sense is not None and sense.is_entity and sense.top == "furniture":
            return name
    return None
