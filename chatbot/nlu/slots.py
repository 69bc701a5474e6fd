"""Slot values, what is wrong with them, and the modifiers they carry.

The checks here decide which readings are impossible ("put the sofa in the cup"),
incomplete ("put the cup down") or absurd ("a billion apples"); the modifiers are the
paper's Table I: number, size, colour, owner, determiner, negation.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

from asp.goals import MAX_COUNT
from chatbot.nlu.mentions import Mention, MentionKind
from kb.frames import ROBOT, SPEAKER, Action, Attr, Modifier
from kb.lexicon import colour_of

# The most things one command may ask for: the planner's cap on a whole task (the
# robot carries one at a time), so that a count the parser lets through is one the
# goal can take.


class ProblemKind(StrEnum):
    """Why a reading cannot be planned as it stands."""

    UNKNOWN_WORD = "unknown_word"
    UNKNOWN_NAME = "unknown_name"
    UNRESOLVED_PRONOUN = "unresolved_pronoun"
    UNSUPPORTED_VERB = "unsupported_verb"
    NO_ACTION = "no_action"
    MISSING_OBJECT = "missing_object"
    MISSING_GOAL = "missing_goal"
    ABSURD_COUNT = "absurd_count"
    IMPOSSIBLE = "impossible"
    BAD_NUMBER = "bad_number"
    """A count that is no whole number of things: "-3", "2.5", "zero", "half"."""
    CLASHING_QUALITY = "clashing_quality"
    """Two colours or two sizes said of one thing: "the red blue cup"."""
    TWO_GOALS = "two_goals"
    """One thing sent to two places or two people: "on the desk and on the bed"."""
    CONTRADICTION = "contradiction"
    """A thing to do that the same utterance says not to do."""


@dataclass(frozen=True)
class Problem:
    kind: ProblemKind
    words: str
    """The words concerned, as said."""
    frame: int | None = None
    slot: str | None = None
    detail: str = ""


@dataclass(frozen=True)
class SlotMentions:
    """The mentions a frame's object, source and goal came from."""

    object: Mention | None = None
    source: Mention | None = None
    goal: Mention | None = None


def slot_name(
    mention: Mention | None, slot: str, index: int, problems: list[Problem]
) -> str | None:
    if mention is None:
        return None
    if mention.kind is MentionKind.UNKNOWN:
        problems.append(Problem(ProblemKind.UNKNOWN_WORD, mention.text, index, slot))
        return None
    if mention.kind is MentionKind.UNKNOWN_NAME:
        problems.append(Problem(ProblemKind.UNKNOWN_NAME, mention.text, index, slot))
    if mention.name is None:
        problems.append(Problem(ProblemKind.UNRESOLVED_PRONOUN, mention.text, index, slot))
    return mention.name


def check_frame(
    action: Action,
    verb: str,
    slots: SlotMentions,
    names: dict[str, str | None],
    index: int,
    problems: list[Problem],
) -> None:
    """Add the problems that make a frame impossible or incomplete."""
    thing = slots.object
    if action in (Action.GET, Action.GIVE, Action.BRING, Action.PUT, Action.FIND):
        if thing is None:
            problems.append(Problem(ProblemKind.MISSING_OBJECT, verb, index))
        elif thing.top in ("room", "furniture") or (
            thing.top == "human" and action is not Action.BRING and action is not Action.FIND
        ):
            detail = "person" if thing.top == "human" else f"cannot {action}"
            problems.append(Problem(ProblemKind.IMPOSSIBLE, thing.text, index, "object", detail))
        elif thing.top == "human" and names["goal"] not in (None, SPEAKER):
            # "take James from the counter to the study" (bring): guiding a person
            problems.append(Problem(ProblemKind.IMPOSSIBLE, thing.text, index, "object", "person"))
    if action is Action.MOVE and names["goal"] is None and slots.goal is None:
        problems.append(Problem(ProblemKind.MISSING_GOAL, "", index, detail="move"))
    if action is Action.PUT and names["goal"] is None and slots.goal is None:
        said = (names["object"] or "").replace("_", " ")
        problems.append(Problem(ProblemKind.MISSING_GOAL, said, index))
    goal = slots.goal
    if action is Action.PUT and goal is not None and goal.top in ("object", "human"):
        problems.append(Problem(ProblemKind.IMPOSSIBLE, goal.text, index, "goal", "not a place"))
    if action is Action.MOVE and goal is not None and goal.top == "object":
        problems.append(Problem(ProblemKind.IMPOSSIBLE, goal.text, index, "goal", "not a place"))
    for mention in (slots.object, slots.source, slots.goal):
        if mention is not None and mention.number is not None and mention.number > MAX_COUNT:
            problems.append(
                Problem(ProblemKind.ABSURD_COUNT, mention.text, index, detail=str(mention.number))
            )


def frame_modifiers(
    negated: bool,
    slots: SlotMentions,
    names: dict[str, str | None],
    problems: list[Problem],
    index: int,
) -> list[Modifier]:
    modifiers: list[Modifier] = []
    for slot in ("object", "source", "goal"):
        mention, name = getattr(slots, slot), names[slot]
        if mention is None or name is None or name in (SPEAKER, ROBOT):
            continue
        modifiers.extend(attribute_modifiers(mention, name, problems, index))
    negated = negated or bool(slots.object and slots.object.negated)
    target = names["object"] or names["goal"]
    if negated and target is not None:
        modifiers.append(Modifier(Attr.NEGATION, target, True))
    return list(dict.fromkeys(modifiers))


def attribute_modifiers(
    mention: Mention, name: str, problems: list[Problem], index: int
) -> list[Modifier]:
    out: list[Modifier] = []
    if mention.number is not None and 0 < mention.number <= MAX_COUNT:
        out.append(Modifier(Attr.NUMBER, name, mention.number))
    # of two clashing values neither is kept: the answer to "which?" says the one meant
    colour_clash = bool(mention.clash) and colour_of(mention.clash[0]) is not None
    if mention.clash:
        detail = "|".join(mention.clash)
        clash = Problem(ProblemKind.CLASHING_QUALITY, mention.text, index, "object", detail)
        problems.append(clash)
    if mention.size is not None and (colour_clash or not mention.clash):
        out.append(Modifier(Attr.SIZE, name, mention.size))
    if mention.colour is not None and not colour_clash:
        out.append(Modifier(Attr.COLOUR, name, mention.colour))
    owner = mention.owner
    if owner is not None:
        if owner.name is None:
            problems.append(Problem(ProblemKind.UNRESOLVED_PRONOUN, owner.text, index, "owner"))
        else:
            if owner.kind is MentionKind.UNKNOWN_NAME:
                problems.append(Problem(ProblemKind.UNKNOWN_NAME, owner.text, index, "owner"))
            out.append(Modifier(Attr.OWNER, name, owner.name))
    if mention.kind is MentionKind.TYPE and mention.determiner is not None:
        out.append(Modifier(Attr.DETERMINER, name, mention.determiner.value))
    elif _bare(mention):
        # a bare noun ("bring me coke", "cokes") is indefinite, as "some coke" is; said
        # so, it is not read as a reference to a known one (asp/held_by_others.py)
        out.append(Modifier(Attr.DETERMINER, name, "indefinite"))
    return out


def _bare(mention: Mention) -> bool:
    """Return True for a kind said with no determiner, number, owner or "no"."""
    plain = mention.number is None and mention.owner is None and not mention.negated
    return mention.kind is MentionKind.TYPE and mention.determiner is None and plain
