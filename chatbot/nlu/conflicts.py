"""What one utterance says twice, differently: two places for one thing, two people
for one thing, a thing to do and not to do.

Nothing of it may be dropped in silence (the robot doing half of what was said), so
each becomes a problem the understanding asks about or refuses with the reason. To
see every place said, the places the parser split off are first joined back to the
place before them ("on the counter and the nightstand"), and things it joined to a
place are split off again ("in the cupboard, and the cup on the bed").
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

from chatbot.nlu.mentions import Mention, MentionKind
from chatbot.nlu.places import Argument
from chatbot.nlu.slots import Problem, ProblemKind, SlotMentions
from chatbot.nlu.wordtests import Determiner
from kb.frames import SPEAKER, Action, Attr, Frame

PLACE_TOPS = frozenset({"room", "furniture"})


def joined_places(arguments: Sequence[Argument]) -> tuple[Argument, ...]:
    """Return the arguments with a bare place after a place with a preposition joined to it.

    "on the counter and the nightstand", "to the kitchen, the bedroom and the study":
    the parser hangs the later places on the verb with no preposition, where they would
    read as a thing to carry or be lost.
    """
    ordered = sorted(range(len(arguments)), key=lambda i: arguments[i].mention.head)
    merged: dict[int, Argument] = {}
    gone: set[int] = set()
    last: int | None = None
    for position in ordered:
        argument = arguments[position]
        before = merged.get(last, arguments[last]) if last is not None else None
        joins = (
            before is not None
            and before.case is not None
            and argument.case is None
            and (argument.coordinated or argument.relation == "conj")
            and before.mention.top in PLACE_TOPS
            and argument.mention.top == before.mention.top
        )
        said_better = joins and before is not None and _said_better(before, argument)
        if before is not None and last is not None and said_better:
            # "on the table, the kitchen table": the same place, named better
            merged[last] = replace(before, mention=argument.mention, places=argument.places)
            gone.add(position)
        elif before is not None and last is not None and joins:
            merged[last] = replace(
                before,
                conjuncts=(*before.conjuncts, argument.mention, *argument.conjuncts),
                places=before.places + argument.places,
            )
            gone.add(position)
        else:
            last = position
    kept = [merged.get(i, a) for i, a in enumerate(arguments) if i not in gone]
    return tuple(out for argument in kept for out in _things_split_off(argument))


def _said_better(before: Argument, after: Argument) -> bool:
    first, then = before.mention.text.lower(), after.mention.text.lower()
    return not before.conjuncts and then != first and then.endswith(" " + first)


def _things_split_off(argument: Argument) -> list[Argument]:
    """Return a place argument less the things joined to it, each its own argument.

    "put the remote in the cupboard, and the cup on the bed" with "cup" a conjunct of
    "cupboard": the cup is another thing to put, with its own place.
    """
    if argument.case is None or argument.mention.top not in PLACE_TOPS:
        return [argument]
    things = [m for m in argument.conjuncts if m.top == "object"]
    if not things:
        return [argument]
    first = things[0].head
    place = replace(
        argument,
        conjuncts=tuple(m for m in argument.conjuncts if m.top != "object"),
        places=tuple(p for p in argument.places if p.mention.head < first),
    )
    split = [
        Argument(
            thing, None, "conj", coordinated=True,
            places=tuple(p for p in argument.places if p.mention.head > thing.head),
        )
        for thing in things
    ]
    return [place, *split]


def said_goals(goals: Sequence[Argument]) -> list[tuple[Mention, str | None]]:
    """Return each place said as a goal with its preposition, conjuncts included."""
    out: list[tuple[Mention, str | None]] = []
    for goal in sorted(goals, key=lambda g: g.mention.head):
        for mention in (goal.mention, *goal.conjuncts):
            if all(m.name != mention.name or m.name is None for m, _ in out):
                out.append((mention, goal.case))
    return out


def is_one_thing(thing: Mention) -> bool:
    """Return True for a thing that can be in one place only: "the book", not "a coke"."""
    return (
        thing.determiner is Determiner.DEFINITE
        and not thing.plural
        and (thing.number is None or thing.number == 1)
    )


def two_goals(
    action: Action, things: Sequence[Mention], goals: Sequence[Argument],
    people: Sequence[Mention], index: int,
) -> Problem | None:
    """Return the problem of one thing sent to two places or two people, None if none."""
    if len(things) != 1:
        return None
    thing = things[0]
    places = said_goals(goals)
    if action in (Action.PUT, Action.MOVE, Action.BRING, Action.GET) and len(places) > 1:
        said = [_with_case(m, case) for m, case in places]
        return Problem(ProblemKind.TWO_GOALS, thing.text, index, "goal", " or ".join(said))
    if len(people) > 1 and is_one_thing(thing):
        said = ["you" if m.name == SPEAKER else m.text for m in people]
        return Problem(ProblemKind.TWO_GOALS, thing.text, index, "person", " or ".join(said))
    return None


def _with_case(mention: Mention, case: str | None) -> str:
    where = "the " + mention.text if mention.top in PLACE_TOPS else mention.text
    return f"{case} {where}" if case else where


def contradiction(frames: Sequence[Frame]) -> Problem | None:
    """Return the problem of a frame that the same utterance also says not to do.

    "give Mary two apples but don't give Mary any apples": a negated frame with the
    action and the thing of a frame to do, and the same goal where both say one.
    """
    done = [f for f in frames if not _negated(f)]
    for index, negated in enumerate(frames):
        if not _negated(negated):
            continue
        for frame in done:
            same_goal = negated.goal is None or frame.goal is None or negated.goal == frame.goal
            if frame.action is negated.action and frame.object == negated.object and same_goal:
                fuller = frame if frame.object or frame.goal else negated
                return Problem(ProblemKind.CONTRADICTION, _said(fuller), index)
    return None


def _said(frame: Frame) -> str:
    """Return a frame in a few words for a reply: "give mary the apple", "go to the kitchen"."""
    def name(slot: str | None) -> str:
        return "you" if slot == SPEAKER else (slot or "").replace("_", " ")

    if frame.object is None:
        return f"go to the {name(frame.goal)}" if frame.goal else "go"
    verb = "bring" if frame.action is Action.GET else frame.action.value
    thing = f"the {name(frame.object)}"
    if frame.goal is None:
        return f"{verb} {thing}"
    if frame.action in (Action.PUT, Action.MOVE):
        return f"{verb} {thing} to the {name(frame.goal)}"
    return f"{verb} {thing} to {name(frame.goal).title() if frame.goal != SPEAKER else 'you'}"


def _negated(frame: Frame) -> bool:
    return any(m.attr is Attr.NEGATION and m.value is True for m in frame.modifiers)


def moved_twice(frames: Sequence[Frame], mentions: Sequence[SlotMentions]) -> Problem | None:
    """Return the problem of one thing put in two places by two clauses, None if none.

    "put the book on the desk and put it on the bed": the same book (named, "the", or
    "it") cannot end up in both, so the robot asks where it should go.
    """
    placed: dict[str, tuple[int, Frame]] = {}
    for index, (frame, said) in enumerate(zip(frames, mentions, strict=False)):
        if frame.action is not Action.PUT or frame.object is None or frame.goal is None:
            continue
        if _negated(frame) or said.object is None:
            continue
        earlier = placed.get(frame.object)
        if earlier is not None and _told_apart(earlier[1], frame):
            continue  # "the blue book on the desk and the red one on the table"
        same_one = said.object.kind is MentionKind.PRONOUN or is_one_thing(said.object)
        if earlier is not None and same_one and earlier[1].goal != frame.goal:
            where = [_place_name(earlier[1].goal), _place_name(frame.goal)]
            thing = frame.object.replace("_", " ")
            return Problem(ProblemKind.TWO_GOALS, thing, earlier[0], "goal", " or ".join(where))
        single = is_one_thing(said.object) or said.object.kind is MentionKind.ENTITY
        if earlier is None and single:
            placed[frame.object] = (index, frame)
    return None


def _told_apart(first: Frame, second: Frame) -> bool:
    """Return True when the two frames' things differ in a quality both say."""
    def qualities(frame: Frame) -> dict[object, object]:
        assert frame.object is not None
        return {m.attr: m.value for m in frame.modifiers_of(frame.object)
                if m.attr in (Attr.COLOUR, Attr.SIZE, Attr.OWNER)}
    one, other = qualities(first), qualities(second)
    return any(one[attr] != other[attr] for attr in one.keys() & other.keys())


def _place_name(name: str | None) -> str:
    return f"on the {(name or '').replace('_', ' ')}"
