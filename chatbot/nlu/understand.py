"""Text -> Understanding: frames, or a question to ask, or a reason it cannot be done.

The parser is injected (anything with ``parse(text) -> Parse``) so tests use hand-made
parses and the application the stanza pipeline. User text goes nowhere but the parser:
it is cleaned (control and format characters out, length capped) first, and what comes
back is KB names the lexicon minted or checked.
"""

from __future__ import annotations

import unicodedata
from dataclasses import dataclass, field, replace
from enum import StrEnum
from typing import Any, Protocol

from asp.goals import MAX_COUNT
from chatbot.nlu.caveats import unjudged_qualities
from chatbot.nlu.coref import Discourse
from chatbot.nlu.frames import Reading, read_parse
from chatbot.nlu.idioms import in_plain_words
from chatbot.nlu.leftovers import split_code, unread_words
from chatbot.nlu.new_kinds import new_kinds, slip_of_a_kind
from chatbot.nlu.numbers import BadCount, bad_count
from chatbot.nlu.parse import Parse
from chatbot.nlu.person_places import with_people_located
from chatbot.nlu.slots import Problem, ProblemKind, SlotMentions
from chatbot.nlu.spelling import corrected, correction_text, nearest_word
from kb.frames import SPEAKER, Action, Frame
from kb.lexicon import Lexicon

MAX_CHARS = 500
MAX_WORDS = 80
CAPABILITIES = "I can get, give, bring and put things, find things and people, and go places."


class Parser(Protocol):
    def parse(self, text: str) -> Parse: ...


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


@dataclass(frozen=True)
class Understanding:
    """What one utterance means; at most one of clarify and error is set."""

    text: str
    frames: tuple[Frame, ...] = ()
    clarify: Clarify | None = None
    error: str | None = None
    mentions: tuple[SlotMentions, ...] = field(default=(), compare=False)
    unjudged: tuple[str, ...] = field(default=(), compare=False)
    """Adjectives of the objects the robot cannot judge ("heaviest"): the frames ignore them."""
    corrections: tuple[tuple[str, str], ...] = field(default=(), compare=False)
    """(typed, read as): unknown words read as the known word a slip away (spelling.py)."""
    unread: tuple[str, ...] = field(default=(), compare=False)
    """What no frame used, as typed ("blorp", ":- not in(cup,desk)."): named back."""
    new_kinds: tuple[str, ...] = field(default=(), compare=False)
    """Kinds of things named that the lexicon did not know ("pen"): each is a kind of
    object from now on (kb.frames.Command)."""
    strangers: tuple[str, ...] = field(default=(), compare=False)
    """Names of people the robot does not know, as the frames call them ("peter"): each
    is a person to look for (kb.frames.Command)."""

    def __post_init__(self) -> None:
        if self.clarify is not None and self.error is not None:
            raise ValueError("an understanding either asks or fails, not both")
        if self.error is not None and self.frames:
            raise ValueError("an understanding that failed has no frames")

    @property
    def ok(self) -> bool:
        return self.clarify is None and self.error is None and bool(self.frames)

    def to_json(self) -> dict[str, Any]:
        """Return the DESIGN.md parse shape: text, frames, clarify, error."""
        return {
            "text": self.text,
            "frames": [f.to_json() for f in self.frames],
            "clarify": None if self.clarify is None else self.clarify.to_json(),
            "error": self.error,
            **({"corrections": [list(c) for c in self.corrections]} if self.corrections else {}),
            **({"unread": list(self.unread)} if self.unread else {}),
            **({"strangers": list(self.strangers)} if self.strangers else {}),
            **({"new_kinds": list(self.new_kinds)} if self.new_kinds else {}),
        }


def clean_text(text: str) -> str:
    """Return the text in NFKC form with control/format characters as spaces, trimmed."""
    normal = unicodedata.normalize("NFKC", text)
    kept = (" " if unicodedata.category(ch)[0] == "C" else ch for ch in normal)
    return " ".join("".join(kept).split())


class Understander:
    """Parses utterances with an injected parser and reads them with one lexicon."""

    def __init__(self, parser: Parser, lexicon: Lexicon) -> None:
        self.parser = parser
        self.lexicon = lexicon

    def understand(
        self, text: str, discourse: Discourse | None = None, correcting: bool = False
    ) -> Understanding:
        """Return what ``text`` asks for; ``discourse`` (updated) links pronouns to turns.

        ``correcting``: this is the text with slips mended already; mend no more.
        """
        discourse = discourse if discourse is not None else Discourse()
        cleaned = clean_text(text) if isinstance(text, str) else ""
        refusal = _refusal(cleaned, text if isinstance(text, str) else "")
        if refusal is None:
            refusal = count_refusal(bad_count(text))
        if refusal is not None:
            return Understanding(cleaned, error=refusal)
        english, code = split_code(cleaned)
        if code and not any(ch.isalpha() for ch in english):
            return Understanding(cleaned, error=f"I didn't understand that. {CAPABILITIES}")
        try:
            parse = self.parser.parse(in_plain_words(english))
        except Exception as error:  # a parser bug must not end the conversation
            return Understanding(cleaned, error=f"I could not read that sentence ({error}).")
        saved = list(discourse.mentions)
        reading = read_parse(parse, self.lexicon, discourse)
        reading = with_people_located(reading, parse, self.lexicon)
        understanding = judge(cleaned, reading)
        if understanding.error is not None:
            discourse.mentions[:] = saved  # a refused command leaves no antecedents
            if not correcting:
                return self._with_slips_mended(understanding, reading, parse, discourse)
            return understanding
        unjudged = unjudged_qualities(parse, reading.mentions, self.lexicon)
        unread = unread_words(parse, reading.mentions, self.lexicon, unjudged)
        unread = (*unread, code) if code else unread
        return replace(understanding, unjudged=unjudged, unread=unread)

    def _with_slips_mended(
        self, failed: Understanding, reading: Reading, parse: Parse, discourse: Discourse
    ) -> Understanding:
        """Return the understanding of the text with its unknown words read as the
        known words a slip away, else as new kinds of things (new_kinds.py), or
        ``failed`` if neither makes it understood."""
        text, corrections = failed.text, []
        for problem in reading.problems:
            if problem.kind is not ProblemKind.UNKNOWN_WORD:
                continue
            for typed in problem.words.split():
                meant = nearest_word(typed, self.lexicon)
                if meant is not None and (typed, meant) not in corrections:
                    corrections.append((typed, meant))
                    text = corrected(text, typed, meant)
        if not corrections:
            return self._with_new_kinds(failed, reading, parse, discourse)
        again = self.understand(text, discourse, correcting=True)
        if again.error is not None:
            # "I can't carry the refrigerator" says more than "I don't know 'refridgerater'"
            error = f"{correction_text(tuple(corrections))} {again.error}"
            return Understanding(failed.text, error=error)
        return replace(again, text=failed.text, corrections=tuple(corrections))


    def _with_new_kinds(
        self, failed: Understanding, reading: Reading, parse: Parse, discourse: Discourse
    ) -> Understanding:
        kinds = new_kinds(reading, parse, self.lexicon)
        if not kinds:
            return failed
        slips = [(kind, slip_of_a_kind(kind, self.lexicon)) for kind in kinds]
        if all(meant for _, meant in slips):
            text = failed.text
            for typed, meant in slips:
                text = corrected(text, typed, str(meant))
            mended = self.understand(text, discourse, correcting=True)
            if mended.error is None:
                read_as = tuple((typed, str(meant)) for typed, meant in slips)
                return replace(mended, text=failed.text, corrections=read_as)
        lexicon = self.lexicon.with_kinds(kinds)
        again = Understander(self.parser, lexicon).understand(failed.text, discourse, True)
        if again.error is not None:
            return failed
        return replace(again, new_kinds=kinds)


def _refusal(cleaned: str, raw: str) -> str | None:
    if len(raw) > MAX_CHARS * 4 or len(cleaned) > MAX_CHARS:
        return (
            f"That is too long for me ({len(raw)} characters): please say it in under {MAX_CHARS}."
        )
    if not cleaned:
        return "I didn't get a command. Tell me what to do, for example 'bring me a coke'."
    if not any(ch.isalpha() for ch in cleaned):
        return f"I didn't understand that. {CAPABILITIES}"
    if len(cleaned.split()) > MAX_WORDS:
        return f"That is too long for me: please use fewer than {MAX_WORDS} words."
    return None


_ERRORS = (
    ProblemKind.CONTRADICTION,
    ProblemKind.UNSUPPORTED_VERB,
    ProblemKind.UNKNOWN_WORD,
    ProblemKind.IMPOSSIBLE,
    ProblemKind.ABSURD_COUNT,
    ProblemKind.NO_ACTION,
)
_QUESTIONS = (
    ProblemKind.TWO_GOALS,
    ProblemKind.CLASHING_QUALITY,
    ProblemKind.UNKNOWN_NAME,
    ProblemKind.UNRESOLVED_PRONOUN,
    ProblemKind.MISSING_OBJECT,
    ProblemKind.MISSING_GOAL,
)


def judge(text: str, reading: Reading) -> Understanding:
    """Return the understanding of a reading: an error first, then a question, else frames."""
    for kind in _ERRORS:
        problem = next((p for p in reading.problems if p.kind is kind), None)
        if problem is not None:
            return Understanding(text, error=error_message(problem))
    located = _people_said_where(reading)
    strangers = tuple(dict.fromkeys(
        p.words.lower() for p in reading.problems if _is_stranger(p, located)
    ))
    for kind in _QUESTIONS:
        problem = next(
            (p for p in reading.problems if p.kind is kind and not _is_stranger(p, located)),
            None,
        )
        if problem is not None:
            return Understanding(
                text,
                reading.frames,
                clarify=question_for(problem, reading),
                mentions=reading.mentions,
            )
    return Understanding(text, reading.frames, mentions=reading.mentions, strangers=strangers)


def _people_said_where(reading: Reading) -> frozenset[str]:
    """Return the names the command says where to find ("find Sarah in the kitchen",
    "bring a coke to Peter in the dining room": person_places.py)."""
    return frozenset(
        f.object for f in reading.frames
        if f.action is Action.FIND and f.object is not None and f.source is not None
    )


def _is_stranger(problem: Problem, located: frozenset[str]) -> bool:
    """Return True for a person's name the robot does not know, as the one to find or
    to serve, where the command says where they are ("find Sarah in the kitchen"): like
    an object nobody has seen, the robot takes it that they are there and looks for
    them (Algorithm 1). With nowhere said ("give Peter an apple") it asks who they are
    (a whole house is no place to look for a stranger), and it asks whose a thing is
    ("Peter's cup"): the robot cannot look for an owner."""
    return (
        problem.kind is ProblemKind.UNKNOWN_NAME
        and problem.slot in ("object", "goal")
        and problem.words.isalpha()
        and problem.words.lower() in located
    )


def error_message(problem: Problem) -> str:
    """Return the sentence that tells a person why a command cannot be done."""
    words = _quote(problem.words)
    if problem.kind is ProblemKind.UNSUPPORTED_VERB:
        return f"Sorry, I can't {words} yet. {CAPABILITIES}"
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
