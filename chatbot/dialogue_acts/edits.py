"""The last task rewritten by a fragment: a task added, a slot replaced, two things swapped.

The task is its frames; a fragment names people, things, places, numbers and qualities,
and each goes to the slot it fits in the frame it is about: a person to the recipient
("Mary too" after "bring James a bowl"), a number or a colour to the thing ("make that
two", "the red one"), a place to where it goes or where it comes from. What the
fragment takes back ("not James") says which frame and which value it is about.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

from chatbot.dialogue_acts.fragment_words import ANY_QUALITY
from chatbot.dialogue_acts.fragments import Fragment, Mode, Part, Said
from chatbot.nlu.rewrite import rename
from kb.frames import SPEAKER, Action, Attr, Frame, Modifier
from kb.snapshot import KnowledgeSnapshot

_THING_ATTRS = (Attr.NUMBER, Attr.COLOUR, Attr.SIZE, Attr.DETERMINER, Attr.OWNER)


def edited(
    fragment: Fragment, frames: Sequence[Frame], snapshot: KnowledgeSnapshot
) -> tuple[Frame, ...] | None:
    """Return the task as the fragment leaves it; None if the fragment fits no frame."""
    if not frames:
        return None
    if fragment.mode is Mode.SWAP:
        return _order_swapped(frames) or _swapped(frames)
    positive = fragment.positive
    if not positive and fragment.negated and not any(
        _holds(f, s, snapshot) for f in frames for s in fragment.negated
    ):
        return tuple(frames)  # "not a coke though" of a drink: the task as it stands
    if not positive:
        return None
    if fragment.mode in (Mode.FIRST, Mode.LAST):
        return _ordered(positive, tuple(frames), snapshot, first=fragment.mode is Mode.FIRST)
    if fragment.mode is Mode.REFINE:
        return _refined(positive, tuple(frames), snapshot)
    if fragment.mode is Mode.EACH:  # "just one each": every thing of the task
        each = [_rewritten(f, positive, snapshot) if _fits(f, positive[0]) else f
                for f in frames]
        return None if any(f is None for f in each) else tuple(f for f in each if f)
    if fragment.mode is Mode.ADD:
        # "Alex as well, and two for me": a frame for each share, like the last one
        added = [_rewritten(frames[-1], share, snapshot) for share in _shares(positive)]
        return None if any(a is None for a in added) else (*frames, *filter(None, added))
    return _replaced(fragment, tuple(frames), snapshot)


def replaces_a_place(
    fragment: Fragment, frames: Sequence[Frame], snapshot: KnowledgeSnapshot
) -> bool:
    """Return True for a correction naming a place where the task names one already
    ("no, on the bed" after "put the cup on the desk"): no hint where to look."""
    if fragment.mode is not Mode.REPLACE:
        return False
    places = [s for s in fragment.positive if s.part is Part.PLACE]
    held = any(
        _top(getattr(f, slot), snapshot) in ("room", "furniture")
        for f in frames
        for slot in ("goal", "source")
    )
    return bool(places) and held


def _replaced(
    fragment: Fragment, frames: tuple[Frame, ...], snapshot: KnowledgeSnapshot
) -> tuple[Frame, ...] | None:
    positive = list(fragment.positive)
    # "no, not James, Mary": every slot naming James names Mary
    for taken in fragment.negated:
        if taken.part is not Part.PERSON or taken.name is None:
            continue
        instead = next((s for s in positive if s.part is Part.PERSON), None)
        if instead is not None and instead.name is not None and _names(frames, taken.name):
            things = [s for s in positive if s.part is Part.THING]
            # "and the pepsi's for Alex, not Mary": only the pepsi goes to Alex
            if things and any(not all(_holds(f, t, snapshot) for t in things) for f in frames):
                frames = tuple(
                    rename((f,), taken.name, instead.name)[0]
                    if all(_holds(f, t, snapshot) for t in things) else f
                    for f in frames)
                positive = [s for s in positive if s is not instead and s not in things]
            else:
                frames = rename(frames, taken.name, instead.name)
                positive.remove(instead)
    if not positive:
        return frames
    if any(s.whose for s in positive):
        return _whose_part(positive, frames, snapshot)
    split = _split_off(positive, frames, snapshot)
    if split is not None:
        return split
    shares = _shares(positive)
    if len(shares) > 1:
        return _shared_out(shares, frames, snapshot)
    index = _target(frames, fragment.negated, positive, snapshot)
    if index is None:
        return None
    rewritten = _rewritten(frames[index], tuple(positive), snapshot)
    if rewritten is None:
        return None
    return (*frames[:index], rewritten, *frames[index + 1 :])


def _whose_part(
    said: Sequence[Said], frames: tuple[Frame, ...], snapshot: KnowledgeSnapshot
) -> tuple[Frame, ...] | None:
    """Return the task with the frame for the person said rewritten ("make James's a
    coke": James's beer is a coke); None when no frame is for them."""
    whose = [s for s in said if s.whose]
    rest = [s for s in said if not s.whose]
    for index in range(len(frames) - 1, -1, -1):
        if rest and all(_same_person(frames[index].goal, s.name, snapshot) for s in whose):
            rewritten = _rewritten(frames[index], rest, snapshot)
            if rewritten is None:
                return None
            return (*frames[:index], rewritten, *frames[index + 1 :])
    return None


def _split_off(
    said: Sequence[Said], frames: tuple[Frame, ...], snapshot: KnowledgeSnapshot
) -> tuple[Frame, ...] | None:
    """Return the task with part of a counted thing told apart ("one of them should be
    green" after "take two apples to Alex": a green one and one more); None unless a
    number said of the task's things is fewer than a frame counts."""
    part = next((s for s in said if s.partitive and s.number), None)
    if part is None or part.number is None:
        return None
    for index in range(len(frames) - 1, -1, -1):
        frame = frames[index]
        count = _count(frame) if frame.object is not None else 0
        if count <= part.number or frame.action is Action.MOVE:
            continue
        told = _rewritten(frame, said, snapshot)
        if told is None:
            return None
        assert frame.object is not None
        kind = _kind(frame.object, snapshot)
        rest = _object_set(frame, kind, _counted(frame.modifiers_of(frame.object), kind,
                                                 count - part.number))
        return (*frames[:index], told, rest, *frames[index + 1 :])
    return None


def _same_person(one: str | None, other: str | None, snapshot: KnowledgeSnapshot) -> bool:
    """Return True for the same person, "me" and the speaker's own name alike."""
    names = {one, other}
    return one == other or names == {SPEAKER, snapshot.speaker}


def _shares(said: Sequence[Said]) -> list[list[Said]]:
    """Return what is said cut where a second thing or count begins: "one for me and
    one for James" is two shares, "two oranges and an apple" two, "Mary, the red one" one."""
    shares: list[list[Said]] = []
    for index, part in enumerate(said):
        counted = part.part in (Part.NUMBER, Part.THING)
        after = said[index + 1] if index + 1 < len(said) else None
        # "Alex as well, and two for me": a count before its own person starts a share
        own_person = after is not None and after.part is Part.PERSON and bool(shares) and any(
            p.part is Part.PERSON for p in shares[-1]
        )
        if not shares or counted and (own_person or any(
            p.part in (Part.NUMBER, Part.THING) for p in shares[-1]
        )):
            shares.append([part])
        else:
            shares[-1].append(part)
    return shares


def _shared_out(
    shares: Sequence[Sequence[Said]], frames: tuple[Frame, ...], snapshot: KnowledgeSnapshot
) -> tuple[Frame, ...] | None:
    """Return the task with its last thing's frame said again as one frame a share ("a
    couple of beers" ... "one for me and one for James": a beer each); None when a share
    fits no slot of it."""
    index = next((i for i in range(len(frames) - 1, -1, -1) if _fits(frames[i], shares[0][0])),
                 None)
    if index is None:
        return None
    said_again = [_rewritten(frames[index], share, snapshot) for share in shares]
    if any(f is None for f in said_again):
        return None
    return (*frames[:index], *(f for f in said_again if f is not None), *frames[index + 1 :])


def _ordered(
    said: Sequence[Said], frames: tuple[Frame, ...], snapshot: KnowledgeSnapshot, *, first: bool
) -> tuple[Frame, ...] | None:
    """Return the frames that hold what is said moved to the front (or the end), the
    others in their order; None when no frame, or every frame, holds it."""
    named = [f for f in frames if all(_holds(f, s, snapshot) for s in said)]
    if not named or len(named) == len(frames):
        return None
    rest = [f for f in frames if f not in named]
    return (*named, *rest) if first else (*rest, *named)


def _refined(
    said: Sequence[Said], frames: tuple[Frame, ...], snapshot: KnowledgeSnapshot
) -> tuple[Frame, ...] | None:
    """Return the task with its thing narrowed to the kind said ("an orange is fine" after
    "bring me some food"), and told better by the qualities said after it ("an apple, the
    green kind"); None when no thing asked for is a wider kind of it, or the same kind
    with qualities said."""
    thing_said = said[0]
    if thing_said.name is None or thing_said.name not in snapshot.types:
        return None
    for index in range(len(frames) - 1, -1, -1):
        thing = frames[index].object
        if thing is None or thing in snapshot.entities:
            continue
        same = thing == thing_said.name and len(said) > 1
        if same or thing in snapshot.types and thing != thing_said.name and (
            snapshot.types.is_a(thing_said.name, thing)
        ):
            narrowed = _rewritten(_with_thing(frames[index], thing_said, snapshot), said[1:],
                                  snapshot)
            if narrowed is None:
                return None
            return (*frames[:index], narrowed, *frames[index + 1 :])
    return None


def _names(frames: Sequence[Frame], name: str) -> bool:
    return any(name in (f.object, f.source, f.goal) for f in frames)


def _target(
    frames: Sequence[Frame],
    taken: Sequence[Said],
    positive: Sequence[Said],
    snapshot: KnowledgeSnapshot,
) -> int | None:
    """Return the frame a correction is about: the last that holds what it takes back,
    else the last that has a slot for what it names."""
    for index in range(len(frames) - 1, -1, -1):
        if taken and all(_holds(frames[index], s, snapshot) for s in taken):
            return index
    # "actually two towels": the frame of that kind of thing, wherever it is in the task
    things = [s for s in positive if s.part is Part.THING]
    for index in range(len(frames) - 1, -1, -1):
        if things and all(_holds(frames[index], s, snapshot) for s in things):
            return index
    for index in range(len(frames) - 1, -1, -1):
        if all(_fits(frames[index], s) for s in positive):
            return index
    return None


def _holds(frame: Frame, said: Said, snapshot: KnowledgeSnapshot) -> bool:
    """Return True if the frame has what ``said`` names ("not two": two of its thing)."""
    thing = frame.object
    if said.part is Part.NUMBER:
        return thing is not None and _count(frame) == said.number
    if said.part is Part.QUALITY:
        if thing is None:
            return False
        qualities = {m.value for m in frame.modifiers_of(thing)}
        return bool({said.colour, said.size} & qualities)
    if said.part is Part.THING:
        return thing is not None and said.name in (thing, _kind(thing, snapshot))
    return said.name in (frame.object, frame.source, frame.goal)


def _fits(frame: Frame, said: Said) -> bool:
    if said.part in (Part.NUMBER, Part.QUALITY, Part.THING):
        return frame.object is not None and frame.action is not Action.MOVE
    return True


def _count(frame: Frame) -> int:
    thing = frame.object
    numbers = [m.value for m in frame.modifiers if m.of == thing and m.attr is Attr.NUMBER]
    return int(numbers[0]) if numbers else 1


def _kind(name: str, snapshot: KnowledgeSnapshot) -> str:
    """Return the type of a known thing, or the name when it is a type already."""
    entity = snapshot.entities.get(name)
    return entity.type if entity is not None else name


def _rewritten(
    frame: Frame, said: Sequence[Said], snapshot: KnowledgeSnapshot
) -> Frame | None:
    """Return the frame with each part said put in its slot; None if one fits no slot."""
    out: Frame | None = frame
    for part in said:
        if out is None:
            return None
        out = _with(out, part, snapshot)
    return out


def _with(frame: Frame, said: Said, snapshot: KnowledgeSnapshot) -> Frame | None:
    if said.part is Part.PERSON and said.name is not None:
        return _with_person(frame, said.name, snapshot)
    if said.part is Part.PLACE and said.name is not None:
        return _with_place(frame, said.name, said.source, snapshot)
    if frame.object is None or frame.action is Action.MOVE:
        return None
    if said.part is Part.THING and said.name is not None:
        return _with_thing(frame, said, snapshot)
    kind = _kind(frame.object, snapshot)
    modifiers = list(frame.modifiers_of(frame.object))
    if said.part is Part.NUMBER and said.number is not None:
        modifiers = _counted(modifiers, kind, said.number)
    elif said.part is Part.QUALITY:
        modifiers = _qualified(modifiers, kind, said)
        if said.number is not None:  # "two big ones": the number said with the quality
            modifiers = _counted(modifiers, kind, said.number)
        elif said.singular and _count(frame) > 1:  # "just the red one" of two books
            modifiers = _counted(modifiers, kind, 1)
    return _object_set(frame, kind, modifiers)


def _with_person(frame: Frame, person: str, snapshot: KnowledgeSnapshot) -> Frame | None:
    action = frame.action
    if action is Action.FIND and _is_person(frame.object, snapshot):
        return replace(frame, object=person)
    if action is Action.MOVE:
        return replace(frame, goal=person) if _is_person(frame.goal, snapshot) else None
    if frame.object is None:
        return None
    # "and one for Mary" after "put an apple on the table": hers is brought to her
    kept = action if action in (Action.GIVE, Action.BRING) else Action.BRING
    return replace(frame, action=kept, goal=person)


def _with_place(
    frame: Frame, place: str, source: bool, snapshot: KnowledgeSnapshot
) -> Frame | None:
    top = _top(place, snapshot)
    if source:
        return replace(frame, source=place)
    # "no, the dining table": the place said before, of the same kind if two are said
    held = [slot for slot in ("goal", "source") if _top(getattr(frame, slot), snapshot)
            in ("room", "furniture")]
    if held:
        alike = [slot for slot in held if _top(getattr(frame, slot), snapshot) == top]
        slot = (alike or held)[0]
        return replace(frame, goal=place) if slot == "goal" else replace(frame, source=place)
    if frame.action in (Action.GET, Action.FIND) and frame.object is not None:
        return replace(frame, source=place)
    if frame.action is Action.MOVE:
        return replace(frame, goal=place)
    if frame.object is None:
        return None
    # a thing goes onto furniture (put) or into a room (bring)
    action = Action.PUT if top == "furniture" else Action.BRING
    return replace(frame, action=action, goal=place)


def _with_thing(frame: Frame, said: Said, snapshot: KnowledgeSnapshot) -> Frame:
    assert frame.object is not None and said.name is not None
    modifiers: list[Modifier] = []
    if said.colour and said.colour != ANY_QUALITY:
        modifiers.append(Modifier(Attr.COLOUR, said.name, said.colour))
    if said.size and said.size != ANY_QUALITY:
        modifiers.append(Modifier(Attr.SIZE, said.name, said.size))
    if said.owner:
        modifiers.append(Modifier(Attr.OWNER, said.name, said.owner))
    if said.definite is not None:
        value = "definite" if said.definite else "indefinite"
        modifiers.append(Modifier(Attr.DETERMINER, said.name, value))
    if said.number is not None:
        modifiers = _counted(modifiers, said.name, said.number)
    elif said.definite is None:
        # "and an orange too" says one; "and oranges"... says as many as the last
        count = _count(frame)
        modifiers = _counted(modifiers, said.name, count) if count > 1 else modifiers
    return _object_set(frame, said.name, modifiers)


def _counted(modifiers: Sequence[Modifier], kind: str, number: int) -> list[Modifier]:
    kept = [m for m in modifiers if m.attr not in (Attr.NUMBER, Attr.DETERMINER)]
    if number > 1:
        return [*kept, Modifier(Attr.NUMBER, kind, number)]
    return [*kept, Modifier(Attr.DETERMINER, kind, "indefinite")]


def _qualified(modifiers: Sequence[Modifier], kind: str, said: Said) -> list[Modifier]:
    """Return the modifiers with the qualities said put in (any colour: none)."""
    replaced = {Attr.COLOUR} if said.colour else set()
    replaced |= {Attr.SIZE} if said.size else set()
    replaced |= {Attr.OWNER} if said.owner else set()
    kept = [m for m in modifiers if m.attr not in replaced]
    if said.colour and said.colour != ANY_QUALITY:
        kept.append(Modifier(Attr.COLOUR, kind, said.colour))
    if said.size and said.size != ANY_QUALITY:
        kept.append(Modifier(Attr.SIZE, kind, said.size))
    if said.owner:
        kept.append(Modifier(Attr.OWNER, kind, said.owner))
    return kept


def _object_set(frame: Frame, thing: str, modifiers: Sequence[Modifier]) -> Frame:
    """Return the frame about ``thing`` with its modifiers (the old thing's dropped)."""
    old = frame.object
    others = tuple(m for m in frame.modifiers if m.of != old)
    own = tuple(replace(m, of=thing) for m in modifiers if m.attr in _THING_ATTRS)
    return replace(frame, object=thing, modifiers=(*others, *own))


def _top(name: str | None, snapshot: KnowledgeSnapshot) -> str | None:
    if name is None:
        return None
    entity = snapshot.entities.get(name)
    kind = entity.type if entity is not None else name
    return snapshot.types.top(kind) if kind in snapshot.types else None


def _is_person(name: str | None, snapshot: KnowledgeSnapshot) -> bool:
    if name is None:
        return False
    if name == SPEAKER:
        return True
    entity = snapshot.entities.get(name)
    kind = entity.type if entity is not None else name
    return kind in snapshot.types and snapshot.types.top(kind) == "human"


def _order_swapped(frames: Sequence[Frame]) -> tuple[Frame, ...] | None:
    """Return a task of two parts said in order ("first ..., then ...") the other way
    round: "swap them" of an order is the order; None for any other task."""
    if len(frames) != 2 or not frames[1].then or frames[0].then:
        return None
    first, second = frames
    return (replace(second, then=False), replace(first, then=True))


def _swapped(frames: Sequence[Frame]) -> tuple[Frame, ...] | None:
    """Return the last two frames with different things, their things exchanged."""
    with_things = [i for i, f in enumerate(frames) if f.object is not None]
    if len(with_things) < 2:
        return None
    first, second = with_things[-2], with_things[-1]
    a, b = frames[first], frames[second]
    if a.object == b.object:
        if a.goal is None or b.goal is None or a.goal == b.goal:
            return None
        # "the blue book to Mary and the red one to James" ... "swap them": where each goes
        out = list(frames)
        out[first], out[second] = replace(a, goal=b.goal), replace(b, goal=a.goal)
        return tuple(out)
    assert a.object is not None and b.object is not None
    out = list(frames)
    out[first] = _object_set(a, b.object, b.modifiers_of(b.object))
    out[second] = _object_set(b, a.object, a.modifiers_of(a.object))
    return tuple(out)
