"""A clause's roles before they become frames, and how they split into one frame each.

One Draft per clause: the things, the places and the people said; ``expand`` yields
one set of slot mentions per thing (or per person, or per place for a bare move),
each with the source and goal said for it.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field

from chatbot.nlu.clauses import Clause
from chatbot.nlu.mentions import Mention
from chatbot.nlu.places import Argument
from chatbot.nlu.slots import SlotMentions
from kb.frames import Action


@dataclass
class Draft:
    """The roles of one clause, sorted out of its arguments."""

    clause: Clause
    action: Action
    objects: list[Argument] = field(default_factory=list)
    source: Argument | None = None
    goal: Argument | None = None
    adverb_goal: str | None = None
    sources: list[Argument] = field(default_factory=list)
    """Every "from" place, for objects that each say their own."""
    recipients: list[Mention] = field(default_factory=list)
    """Every person a thing is for, in word order ("to Mary and to James")."""
    goals: list[Argument] = field(default_factory=list)
    """Every place said as where to, in word order ("on the desk and on the bed")."""


def things_of(draft: Draft) -> tuple[Mention, ...]:
    """Return every thing of the clause, conjuncts included ("a coke and a beer")."""
    if not draft.objects:
        return ()
    return (draft.objects[0].mention, *draft.objects[0].conjuncts)


def expand(draft: Draft, one: bool = False) -> Iterator[SlotMentions]:
    """Yield one set of slot mentions per coordinated object ("a coke and a beer").

    ``one``: the thing was sent to two places or people; yield it once, to the first,
    while the question about which is asked.
    """
    source = draft.source.mention if draft.source else None
    goal = draft.goal.mention if draft.goal else None
    if draft.objects:
        things = things_of(draft)
        people = sorted(draft.recipients, key=lambda m: m.head)
        if one:
            yield SlotMentions(things[0], source, people[0] if goal is None and people else goal)
            return
        if len(people) > 1 and len(things) == 1:
            # "a coke to Mary and to James": one each
            for person in people:
                yield SlotMentions(things[0], _own_source(draft, things, 0) or source, person)
            return
        for position, mention in enumerate(things):
            # "a coke to Mary and a beer to James", "Mary a coke and James a beer"
            own = people[position] if len(people) == len(things) > 1 else goal
            own = _own_goal(draft, things, position) or own
            yield SlotMentions(mention, _own_source(draft, things, position) or source, own)
    else:
        goals = (goal, *draft.goal.conjuncts) if draft.goal is not None else (None,)
        for each in goals:
            yield SlotMentions(None, source, each)


def _own_source(draft: Draft, things: tuple[Mention, ...], position: int) -> Mention | None:
    """Return the "from" place said right after one of several objects, None if shared.

    "a fruit from the fridge and a snack from the cupboard": each has its own;
    "a coke and a beer from the cupboard": one place for both.
    """
    if len(draft.sources) < 2:
        return None
    start = things[position].head
    end = things[position + 1].head if position + 1 < len(things) else draft.clause.end
    own = [a.mention for a in draft.sources if start < a.mention.head < end]
    return own[0] if own else None


def _own_goal(draft: Draft, things: tuple[Mention, ...], position: int) -> Mention | None:
    """Return the place said right after one of several things, None if they share one.

    "put the cup on the desk and the bowl on the bed": each has its own.
    """
    if len(draft.goals) < 2 or len(things) < 2:
        return None
    start = things[position].head
    end = things[position + 1].head if position + 1 < len(things) else draft.clause.end
    own = [a.mention for a in draft.goals if start < a.mention.head < end]
    return own[0] if own else None
