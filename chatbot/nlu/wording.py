"""The robot's words for what it cannot do and what it must ask (questions, refusals).

Built from the problems a reading found (slots.py); understand.py decides which one a
person hears.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum
from typing import Any

from asp.goals import MAX_COUNT
from chatbot.nlu.frames import Reading
from chatbot.nlu.mentions import PRONOUNS
from chatbot.nlu.numbers import BadCount
from chatbot.nlu.slots import Problem, ProblemKind
from kb.frames import SPEAKER, Action
from kb.lexicon_words import NOT_THINGS

CAPABILITIES = "I can get, give, bring and put things, find things and people, and go places."

class ClarifyKind(StrEnum):
    """What a clarifying question asks for."""

    WHICH = "which"
    """Several known things fit: pick one."""
    WHO = "who"
    """A person the robot does not know, or a pronoun for a person."""
    WHAT = "what"
    """A pronoun for a thing, or a missing object."""
    WHERE = "where"
    """A place: where to put it, where to look."""
    CONFIRM = "confirm"
    """Yes or no: shall I do this?"""


@dataclass(frozen=True)
class Clarify:
    """A question for the user, with the choices where there are a few."""

    question: str
    kind: ClarifyKind
    about: str | None = None
    """The name or words the question is about."""
    candidates: tuple[str, ...] = ()
    frame: int | None = None
    slot: str | None = None

    def to_json(self) -> dict[str, Any]:
        return {
            "question": self.question,
            "kind": self.kind.value,
            "about": self.about,
            "candidates": list(self.candidates),
            "frame": self.frame,
            "slot": self.slot,
        }


def error_message(problem: Problem) -> str:
    """Return the sentence that tells a person why a command cannot be done."""
    words = _quote(problem.words)
    if problem.kind is ProblemKind.UNSUPPORTED_VERB:
        return f"Sorry, I can't {words} yet. {CAPABILITIES}"
    if problem.kind is ProblemKind.UNKNOWN_WORD and problem.words.lower() in NOT_THINGS:
        # "I need a break": understood, but no thing the robot could fetch
        return f"I'm afraid a {words} is nothing I can fetch. {CAPABILITIES}"
    if problem.kind is ProblemKind.UNKNOWN_WORD:
        return f"I don't know what '{words}' is, so I can't help with that."
    if problem.kind is ProblemKind.IMPOSSIBLE:
        if problem.slot == "goal" and problem.detail == "not a person":
            return f"I can't do that: I hand things only to people, and the {words} is not one."
        if problem.slot == "goal":
            return f"I can't do that: the {words} is not a place to put or go to."
        if problem.detail == "person":
            return f"Sorry, I can't guide or carry people, so I can't take {words} anywhere."
        return f"I can't do that: I can't pick up or carry the {words}."
    if problem.kind is ProblemKind.CONTRADICTION:
        return (
            f"You asked me to {problem.words} and also not to, so I won't do either. "
            "Please tell me once what you want."
        )
    if problem.kind is ProblemKind.ABSURD_COUNT:
        return (
            f"{problem.detail} is more than I can handle: {_ONE_AT_A_TIME}"
        )
    return f"I didn't understand what you want me to do. {CAPABILITIES}"


_ONE_AT_A_TIME = (
    f"I carry one thing at a time, so I take at most {MAX_COUNT} in one task. "
    "Ask me for fewer, then for the rest."
)


def count_refusal(count: BadCount | None) -> str | None:
    """Return why a count that is no whole number from 1 up cannot be fetched."""
    if count is None:
        return None
    typed = _quote(count.typed)
    if count.range:
        return (
            f"I fetch an exact number of things: how many do you mean by '{typed}'? "
            "Please say the command again with one number."
        )
    if count.too_big:
        return (
            f"{typed} is more than I can handle: {_ONE_AT_A_TIME}"
        )
    return (
        f"I can only fetch whole things, from 1 to {MAX_COUNT} at a time, so I can't "
        f"fetch '{typed}' of anything. Please say how many you want as a whole number."
    )


def question_for(problem: Problem, reading: Reading) -> Clarify:
    """Return the clarifying question for a problem that the user can settle."""
    words = _quote(problem.words)
    if problem.kind is ProblemKind.CLASHING_QUALITY:
        first, second = problem.detail.split("|")
        return Clarify(
            f"Which do you mean: the {first} {words} or the {second} {words}?",
            ClarifyKind.WHAT, words.lower(), (first, second), problem.frame, "object",
        )
    if problem.kind is ProblemKind.TWO_GOALS:
        return _two_goals_question(problem, reading, words)
    if problem.kind is ProblemKind.UNKNOWN_NAME:
        return Clarify(
            f"Who is {words}?", ClarifyKind.WHO, words.lower(), (), problem.frame, problem.slot
        )
    if problem.kind is ProblemKind.UNRESOLVED_PRONOUN:
        lower = words.lower()
        if lower in ("her", "him", "his", "she", "he"):
            return Clarify(
                f"Who do you mean by '{lower}'?",
                ClarifyKind.WHO,
                lower,
                (),
                problem.frame,
                problem.slot,
            )
        if lower == "there":
            return Clarify(
                "Where do you mean by 'there'?",
                ClarifyKind.WHERE,
                lower,
                (),
                problem.frame,
                problem.slot,
            )
        return Clarify(
            f"What do you mean by '{lower}'?",
            ClarifyKind.WHAT,
            lower,
            (),
            problem.frame,
            problem.slot,
        )
    if problem.kind is ProblemKind.MISSING_GOAL and problem.detail == "move":
        return Clarify("Where should I go?", ClarifyKind.WHERE, None, (), problem.frame, "goal")
    if problem.kind is ProblemKind.MISSING_GOAL:
        thing = f"the {words}" if words else "it"
        return Clarify(
            f"Where should I put {thing}?", ClarifyKind.WHERE, None, (), problem.frame, "goal"
        )
    frame = reading.frames[problem.frame] if problem.frame is not None else None
    action = frame.action.value if frame is not None else "do"
    whom = _whom(reading, problem.frame)
    return Clarify(
        f"What should I {action}{whom}?", ClarifyKind.WHAT, None, (), problem.frame, "object"
    )


def _whom(reading: Reading, index: int | None) -> str:
    """Return " Alex" / " you" for the person a thing not said is for ("bring Alex something")."""
    if index is None or not 0 <= index < len(reading.mentions):
        return ""
    frame, goal = reading.frames[index], reading.mentions[index].goal
    if frame.action not in (Action.BRING, Action.GIVE) or goal is None or goal.top != "human":
        return ""
    return " you" if frame.goal == SPEAKER else f" {_quote(goal.text)}"


def _two_goals_question(problem: Problem, reading: Reading, words: str) -> Clarify:
    frame = reading.frames[problem.frame] if problem.frame is not None else None
    verb = "take" if frame is None or frame.action.value == "move" else frame.action.value
    options = _quote(problem.detail) if len(problem.detail) <= 40 else problem.detail[:80]
    if words.lower() in PRONOUNS and frame is not None and frame.object:
        words = frame.object.replace("_", " ")  # "it" bound to the towel: "the towel"
    if problem.slot == "route":
        question = f"Should I go {options}?"
        return Clarify(question, ClarifyKind.WHERE, None, (), problem.frame, "goal")
    if problem.slot == "person":
        return Clarify(
            f"There is only one {words}: should I {verb} it to {options}?",
            ClarifyKind.WHO, None, (), problem.frame, "goal",
        )
    return Clarify(
        f"The {words} can only go to one place: should I {verb} it {options}?",
        ClarifyKind.WHERE, None, (), problem.frame, "goal",
    )


def unread_text(unread: tuple[str, ...]) -> str:
    """Return what the robot says about words no frame used (none: "")."""
    if not unread:
        return ""
    said = " or ".join(f"'{_quote(w.rstrip('.!?') or w)}'" for w in unread)
    return f"I didn't understand {said}."


def _quote(words: str) -> str:
    """Return user words fit to echo in a reply: printable, short."""
    printable = "".join(ch for ch in words if ch.isprintable())
    return printable if len(printable) <= 40 else printable[:37] + "..."
