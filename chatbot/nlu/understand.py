"""Text -> Understanding: frames, or a question to ask, or a reason it cannot be done.

The parser is injected (anything with ``parse(text) -> Parse``) so tests use hand-made
parses and the application the stanza pipeline. User text goes nowhere but the parser:
it is cleaned (control and format characters out, length capped) first, and what comes
back is KB names the lexicon minted or checked.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass, field, replace
from typing import Any, Protocol

from chatbot.nlu.asides import asides_apart, with_count_named
from chatbot.nlu.caveats import unjudged_qualities
from chatbot.nlu.coref import Discourse
from chatbot.nlu.either import with_either_kind
from chatbot.nlu.frames import Reading, read_parse
from chatbot.nlu.furniture_rooms import with_furniture_named
from chatbot.nlu.gapping import with_shares_said_in_full
from chatbot.nlu.idioms import in_plain_words
from chatbot.nlu.leftovers import split_code, unread_words
from chatbot.nlu.lowercase_names import with_names_capitalised
from chatbot.nlu.new_kinds import new_kinds, slip_of_a_kind
from chatbot.nlu.numbers import bad_count
from chatbot.nlu.parse import Parse
from chatbot.nlu.person_places import with_people_located
from chatbot.nlu.said_where import (
    remember_subjects,
    remember_told,
    statements_of_place,
    subject_words,
    with_people_said_where,
)
from chatbot.nlu.self_corrections import (
    corrected_apart,
    frames_corrected,
    has_action_verb,
    slot_corrected,
)
from chatbot.nlu.slots import Problem, ProblemKind, SlotMentions
from chatbot.nlu.spelling import corrected, correction_text, mended_slips, nearest_word
from chatbot.nlu.statement_words import RELATIONS
from chatbot.nlu.statements import note_mentions
from chatbot.nlu.verbless_orders import fetched_now, with_verb_supplied
from chatbot.nlu.wished_kinds import wished_kinds
from chatbot.nlu.wording import (  # re-exported: the names callers know them by
    CAPABILITIES,
    Clarify,
    count_refusal,
    error_message,
    question_for,
)
from kb.frames import Action, Frame
from kb.lexicon import Lexicon, plural_of

# "the book goes on the bed": a verb that only says where a thing belongs
_PLACING_VERBS = frozenset({"go", "belong"})

MAX_CHARS = 500
MAX_WORDS = 80


class Parser(Protocol):
    def parse(self, text: str) -> Parse: ...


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
        corrected = corrected_apart(text) if isinstance(text, str) else None
        if corrected is not None:
            mended = self._corrected_within(text, corrected, discourse, correcting)
            if mended is not None:
                return mended
        understanding = self._understand(text, discourse, correcting)
        if correcting or understanding.ok and not understanding.unread:
            return understanding
        apart = asides_apart(text) if isinstance(text, str) else None
        if apart is None:
            return understanding
        rest, asides = apart
        saved = list(discourse.mentions)
        for aside in asides:  # "where did the scissors go? search for them": the scissors
            note_mentions(aside, self.lexicon, discourse)
        rest = with_count_named(rest, discourse)  # "we're out of cups ..., put two there"
        again = self._understand(rest, discourse, correcting)
        # a question is asked of what was said ("since you're there": where?), unless
        # the rest asks it too
        if not again.ok or again.unread or (again.clarify and understanding.error is None):
            discourse.mentions[:] = saved
            return understanding
        # "find the keys, I've lost them again": the reason beside it asks nothing
        return replace(again, text=understanding.text)

    def _corrected_within(
        self, text: str, apart: tuple[str, str], discourse: Discourse, correcting: bool
    ) -> Understanding | None:
        """Return the understanding of a command corrected within the line ("James wants
        a bowl. Actually give him two bowls."); None where either part is not understood
        (the line is then read whole)."""
        saved = list(discourse.mentions)
        before, after = apart
        first = self.understand(before, discourse, correcting)
        if first.ok and not has_action_verb(after):
            # "take an apple to James. Sorry, I mean Alex": one slot said anew
            frames = slot_corrected(first.frames, after, self.lexicon)
            if frames is not None:
                return replace(first, text=text, frames=frames)
            discourse.mentions[:] = saved
            return None
        second = self.understand(after, discourse, correcting) if first.ok else first
        if not (first.ok and second.ok) or first.unread or second.unread:
            discourse.mentions[:] = saved
            return None
        return replace(second, text=text, frames=frames_corrected(first.frames, second.frames),
                       strangers=(*first.strangers, *second.strangers),
                       new_kinds=(*first.new_kinds, *second.new_kinds))

    def _understand(
        self, text: str, discourse: Discourse, correcting: bool, as_typed: bool = False
    ) -> Understanding:
        """``as_typed``: the words a slip away from known ones stay as typed (the reading
        with them mended was no better); unknown words may still be new kinds."""
        cleaned = clean_text(text) if isinstance(text, str) else ""
        refusal = _refusal(cleaned, text if isinstance(text, str) else "")
        if refusal is None:
            refusal = count_refusal(bad_count(text))
        if refusal is not None:
            return Understanding(cleaned, error=refusal)
        english, code = split_code(cleaned)
        if code and not any(ch.isalpha() for ch in english):
            return Understanding(cleaned, error=f"I didn't understand that. {CAPABILITIES}")
        if not correcting and not as_typed:
            mended, slips = mended_slips(cleaned, self.lexicon)
            if slips:
                return self._with_slips_read(cleaned, mended, slips, discourse)
        try:
            last_room = next((m.name for m in reversed(discourse.mentions) if m.top == "room"),
                             None)
            plain = with_either_kind(with_furniture_named(english, self.lexicon, last_room),
                                     self.lexicon)
            plain = with_shares_said_in_full(with_names_capitalised(plain, self.lexicon))
            parse = self.parser.parse(in_plain_words(plain))
        except Exception as error:  # a parser bug must not end the conversation
            return Understanding(cleaned, error=f"I could not read that sentence ({error}).")
        saved = list(discourse.mentions)
        said_where = statements_of_place(parse, self.lexicon)
        told = remember_told(parse, self.lexicon, discourse)
        remember_subjects(said_where, discourse)  # "Sarah is in the kitchen, bring *her* ..."
        reading = read_parse(parse, self.lexicon, discourse)
        reading = with_people_located(reading, parse, self.lexicon)
        reading = with_people_said_where(reading, said_where)
        understanding = judge(cleaned, reading)
        if understanding.error is not None:
            discourse.mentions[:] = saved  # a refused command leaves no antecedents
            verbless = self._as_verbless_order(cleaned, reading, parse, discourse, correcting)
            if verbless is not None:
                return verbless
            if not correcting:
                return self._with_slips_mended(understanding, reading, parse, discourse)
            return understanding
        if understanding.clarify is not None and not correcting:
            kinds = wished_kinds(reading, parse, self.lexicon)
            if kinds:  # "I need a pen, bring one over": a pen is a kind to look for
                discourse.mentions[:] = saved
                lexicon = self.lexicon.with_kinds(kinds)
                again = Understander(self.parser, lexicon).understand(cleaned, discourse, True)
                if again.ok:
                    return replace(again, new_kinds=kinds)
                discourse.mentions[:] = saved
        unjudged = unjudged_qualities(parse, reading.mentions, self.lexicon)
        unread = unread_words(
            parse, (*reading.mentions, *reading.wished, *told), self.lexicon,
            (*unjudged, *subject_words(said_where)),
        )
        unread = tuple(u for u in unread if not _names_a_frame_thing(u, understanding.frames))
        unread = (*unread, code) if code else unread
        return replace(understanding, unjudged=unjudged, unread=unread)

    def _as_verbless_order(
        self, text: str, reading: Reading, parse: Parse, discourse: Discourse,
        correcting: bool,
    ) -> Understanding | None:
        """Return the understanding of ``text`` read with the verb it leaves out ("a
        bowl, to me" as "bring a bowl to me": verbless_orders.py), where it was read as
        no order at all and has no verb of its own; None where that does not help."""
        if not any(p.kind is ProblemKind.NO_ACTION for p in reading.problems):
            return None
        if any(w.upos in ("VERB", "AUX") and w.lemma.lower() not in _PLACING_VERBS
               for s in parse.sentences for w in s.words):
            return None  # "Mary is in the kitchen" says something; it is no order
        named = with_either_kind(with_names_capitalised(text, self.lexicon), self.lexicon)
        for supplied in (with_verb_supplied(named), fetched_now(named)):
            if supplied is None:
                continue
            saved = list(discourse.mentions)
            again = self.understand(supplied, discourse, correcting)
            # only a reading with nothing to ask or guess: "dance for me" is no "bring a
            # dance", a kind never heard of
            if again.ok and not (again.unread or again.new_kinds or again.strangers):
                return replace(again, text=text)
            discourse.mentions[:] = saved
        return None

    def _with_slips_read(
        self, text: str, mended: str, slips: tuple[tuple[str, str], ...], discourse: Discourse
    ) -> Understanding:
        """Return the understanding of ``mended`` (``text`` with its slips read as known
        words, spelling.mended_slips), saying how it read them; of ``text`` as typed if
        the mended text is no better understood. (A reading that fails leaves the
        discourse as it was: understand restores it.)"""
        again = self.understand(mended, discourse, correcting=True)
        if again.error is None:
            return replace(again, text=text, corrections=slips)
        as_typed = self._understand(text, discourse, correcting=False, as_typed=True)
        if as_typed.error is None:
            return as_typed
        error = f"{correction_text(slips)} {again.error}"
        return Understanding(text, error=error)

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
        if not kinds or any(kind in RELATIONS for kind in kinds):
            return failed  # "give my friend a coke": a friend is someone, not a thing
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


_RESTATED = frozenset({"my", "the", "a", "an", "his", "her", "your", "their", "our", "that",
                       "this", "i", "mean", "meant"})


def _names_a_frame_thing(words: str, frames: tuple[Frame, ...]) -> bool:
    """Return True for leftover words that only name again a thing the frames act on
    ("i need Jamie's phone. that's me. my phone"): nothing left out of the task."""
    said = [w for w in re.findall(r"[a-z]+", words.lower()) if w not in _RESTATED]
    things = {f.object for f in frames if f.object}
    return len(said) == 1 and any(said[0] in (thing, plural_of(thing)) for thing in things)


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
