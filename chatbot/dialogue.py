"""The turn-based dialogue manager (paper section VI, "parameters ... will be confirmed").

Each user line gets one Reply. Before planning, the frames are checked against what
the KB knows: a place or person named by its kind that fits several entities gets
"Which table: ...?", an unknown name "Who is Lisa?", a thing the robot knows nowhere
"Where should I look for the coke?"; the answer rewrites the frames. Statements of
where things are become assumptions (Source.TOLD). Then the planner is asked for the
plan the robot would run. No Textual here: the app and the replay both drive this.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

from asp.goals import GoalError
from asp.planner import Planner
from asp.request import plan_frames
from chatbot.nlu import answers
from chatbot.nlu.answers import Gist
from chatbot.nlu.caveats import caveat_text
from chatbot.nlu.checks import (
    is_name,
    looks_like_command,
    person_nowhere,
    phrase_modifiers,
    pick,
    reworded,
    sentence,
    source_for_all,
    unknown_whereabouts,
    vague_referent,
)
from chatbot.nlu.coref import Discourse
from chatbot.nlu.corrections import correct
from chatbot.nlu.describe import choice_labels, describe_frames, name_phrase, or_and_list
from chatbot.nlu.reply import Reply, ReplyKind
from chatbot.nlu.rewrite import fill_slot, is_negated, rename, with_quality_chosen
from chatbot.nlu.spelling import correction_text
from chatbot.nlu.statements import Statement, statement_of
from chatbot.nlu.teach import assume_place, introduce_person, learn, lesson_text, remember
from chatbot.nlu.understand import (
    Clarify,
    ClarifyKind,
    Parser,
    Understander,
    Understanding,
    clean_text,
    unread_text,
)
from kb.facts import FactError
from kb.frames import Attr, Frame, FrameError
from kb.lexicon import Lexicon
from kb.snapshot import KnowledgeSnapshot
from kb.store import KnowledgeBase

__all__ = ["Dialogue", "Reply", "ReplyKind"]


@dataclass(frozen=True)
class _Pending:
    """A task waiting for an answer."""

    frames: tuple[Frame, ...]
    question: Clarify
    choices: tuple[str, ...] = ()
    asked_where: bool = False


class Dialogue:
    """One conversation: a KB to read and teach, a parser, a planner, pronoun memory."""

    def __init__(
        self, kb: KnowledgeBase, parser: Parser, planner: Planner, *, confirm: bool = False
    ) -> None:
        self.kb = kb
        self.parser = parser
        self.planner = planner
        self.confirm = confirm
        self.discourse = Discourse()
        self.pending: _Pending | None = None
        self.last_frames: tuple[Frame, ...] = ()
        self._last_choice: tuple[str, tuple[str, ...]] | None = None
        self.caveat = ""
        """What the command asked that the robot cannot judge, said with its plan."""

    def reset(self) -> None:
        """Forget the conversation: the question asked, the task, the mentions."""
        self.pending, self.last_frames, self._last_choice = None, (), None
        self.caveat = ""
        self.discourse.forget()

    def handle(self, text: str) -> Reply:
        """Return the reply to one user line."""
        cleaned = clean_text(text) if isinstance(text, str) else ""
        if not cleaned:
            return Reply("I didn't catch that. Tell me what to do.", ReplyKind.CANNOT)
        gist = answers.gist(cleaned)
        if gist is Gist.CANCEL:
            had_task = self.pending is not None or bool(self.last_frames)
            self.pending, self.last_frames = None, ()
            if answers.words_of(cleaned)[:1] in (["stop"], ["halt"], ["abort"]):
                return Reply("OK, I'll stop.", ReplyKind.CANCELLED)
            return Reply("OK, I won't do it." if had_task else "OK.", ReplyKind.CANCELLED)
        if gist is Gist.WHY:
            return Reply("Let me explain what I am doing.", ReplyKind.EXPLAIN)
        lexicon = self.lexicon()
        if self.pending is not None:
            reply = self._answer(cleaned, gist, lexicon)
            if reply is not None:
                return reply
        if gist is Gist.YES:
            return Reply("Yes? Tell me what to do.", ReplyKind.ACK)
        if gist is Gist.NO:
            return Reply("OK.", ReplyKind.ACK)
        if answers.is_correction(cleaned) and self.last_frames:
            reply = self._correct(cleaned, lexicon)
            if reply is not None:
                return reply
        statement = statement_of(cleaned, lexicon, self.discourse)
        if statement is not None:
            return self._learn(statement)
        return self._command(cleaned, lexicon)

    def lexicon(self) -> Lexicon:
        """Return the lexicon of what the KB knows now (it learns names as we talk)."""
        return Lexicon.from_snapshot(self.kb.snapshot())

    # -- commands --------------------------------------------------------------

    def _command(self, text: str, lexicon: Lexicon) -> Reply:
        understanding = Understander(self.parser, lexicon).understand(text, self.discourse)
        reply = self._understood(understanding)
        # what no frame used is named back with whatever the robot does about the rest
        note = unread_text(understanding.unread)
        return replace(reply, text=f"{note} {reply.text}") if note else reply

    def _understood(self, understanding: Understanding) -> Reply:
        if understanding.error is not None:
            return Reply(understanding.error, ReplyKind.CANNOT)
        said = (correction_text(understanding.corrections), caveat_text(understanding.unjudged))
        self.caveat = " ".join(filter(None, said))
        frames = understanding.frames
        negated = tuple(f for f in frames if is_negated(f))
        if negated and len(negated) == len(frames):
            return self._refrain(negated)
        frames = tuple(f for f in frames if not is_negated(f))
        if understanding.clarify is not None:
            return self._ask(frames, understanding.clarify)
        return self.check_and_plan(frames)

    def check_and_plan(self, frames: tuple[Frame, ...], asked_where: bool = False) -> Reply:
        """Return a question about the frames if the KB cannot settle them, else the plan."""
        snapshot = self.kb.snapshot()
        which = vague_referent(frames, snapshot)
        if which is not None:
            index, slot, name, options = which
            if len(options) == 1:
                return self.check_and_plan(fill_slot(frames, index, slot, options[0]), asked_where)
            if not options:
                return Reply(f"I don't know any {name.replace('_', ' ')} here.", ReplyKind.CANNOT)
            return self._ask_which(frames, index, slot, name, options, snapshot, asked_where)
        if not asked_where:
            person = person_nowhere(frames, snapshot)
            if person is not None:
                index, who = person
                name = name_phrase(who, snapshot.entities, None)
                question = Clarify(
                    f"Where can I find {name}?", ClarifyKind.WHERE, who, (), index, "person"
                )
                return self._ask(frames, question, asked_where=True)
            unknown = unknown_whereabouts(frames, snapshot)
            if unknown is not None:
                index, thing = unknown
                phrase = name_phrase(thing, snapshot.entities, frames[index])
                question = Clarify(
                    f"Where should I look for {phrase}?",
                    ClarifyKind.WHERE,
                    thing,
                    (),
                    index,
                    "source",
                )
                return self._ask(frames, question, asked_where=True)
        if self.confirm and (self.pending is None or self.pending.question.kind != "confirm"):
            question = Clarify(
                f"Shall I {describe_frames(frames, snapshot.entities)}?", ClarifyKind.CONFIRM
            )
            return self._ask(frames, question, asked_where=asked_where)
        return self._plan(frames, snapshot)

    def _plan(self, frames: tuple[Frame, ...], snapshot: KnowledgeSnapshot) -> Reply:
        self.pending = None
        self.last_frames = frames
        try:
            result = plan_frames(frames, snapshot, self.planner)
        except GoalError as error:
            if error.candidates:
                return self._ask_goal_candidates(frames, error, snapshot)
            return Reply(sentence(str(error)), ReplyKind.CANNOT, frames=frames)
        except (FrameError, FactError, ValueError) as error:
            return Reply(sentence(str(error)), ReplyKind.CANNOT, frames=frames)
        except Exception as error:  # a planner bug costs this request, not the conversation
            return Reply(
                f"Something went wrong while planning ({error}).", ReplyKind.CANNOT, frames=frames
            )
        what = describe_frames(frames, snapshot.entities)
        if result.solved:
            text = " ".join(filter(None, (f"OK, I will {what}.", self.caveat)))
            return Reply(text, ReplyKind.PLAN, frames=frames, plan=result)
        reason = result.explanation or f"the planner says {result.status.value}"
        return Reply(f"I can't {what}: {reason}", ReplyKind.CANNOT, frames=frames)

    def _refrain(self, negated: tuple[Frame, ...]) -> Reply:
        entities = self.kb.snapshot().entities
        plain = tuple(
            Frame(
                f.action,
                f.actor,
                f.object,
                f.source,
                f.goal,
                tuple(m for m in f.modifiers if m.attr is not Attr.NEGATION),
            )
            for f in negated
        )
        dropped = {(f.action, f.object) for f in negated}
        self.last_frames = tuple(f for f in self.last_frames if (f.action, f.object) not in dropped)
        return Reply(f"All right, I won't {describe_frames(plain, entities)}.", ReplyKind.ACK)

    # -- questions -------------------------------------------------------------

    def _ask(
        self,
        frames: tuple[Frame, ...],
        question: Clarify,
        choices: tuple[str, ...] = (),
        asked_where: bool = False,
    ) -> Reply:
        self.pending = _Pending(frames, question, choices, asked_where)
        self.last_frames = frames
        return Reply(question.question, ReplyKind.QUESTION, question, choices, frames)

    def _ask_which(
        self,
        frames: tuple[Frame, ...],
        index: int,
        slot: str,
        name: str,
        options: Sequence[str],
        snapshot: KnowledgeSnapshot,
        asked_where: bool,
    ) -> Reply:
        labels = choice_labels(options, snapshot.entities)
        person = name in snapshot.types and snapshot.types.top(name) == "human"
        noun = "person" if person else name.replace("_", " ")
        question = Clarify(
            f"Which {noun}: {or_and_list(labels)}?",
            ClarifyKind.WHICH,
            name,
            tuple(options),
            index,
            slot,
        )
        return self._ask(frames, question, tuple(options), asked_where)

    def _ask_goal_candidates(
        self, frames: tuple[Frame, ...], error: GoalError, snapshot: KnowledgeSnapshot
    ) -> Reply:
        for index, frame in enumerate(frames):
            for slot in ("object", "source", "goal"):
                name = getattr(frame, slot)
                if name in snapshot.types and name not in snapshot.entities:
                    options = tuple(c for c in error.candidates if snapshot.is_a(c, name))
                    if options:
                        return self._ask_which(frames, index, slot, name, options, snapshot, True)
        return Reply(sentence(str(error)), ReplyKind.CANNOT, frames=frames)

    def _answer(self, text: str, gist: Gist, lexicon: Lexicon) -> Reply | None:
        """Return the reply to an answer to the pending question; None if it is not one."""
        pending = self.pending
        assert pending is not None
        question = pending.question
        if question.kind is ClarifyKind.CONFIRM:
            if gist is Gist.YES:
                return self._plan(pending.frames, self.kb.snapshot())
            if gist is Gist.NO:
                self.pending, self.last_frames = None, ()
                return Reply("OK, I won't. What should I do instead?", ReplyKind.CANCELLED)
            return None
        if question.kind is ClarifyKind.WHICH:
            return self._answer_which(text, pending, lexicon)
        if question.kind is ClarifyKind.WHO and question.slot is not None and is_name(question):
            return self._answer_who(text, gist, pending, lexicon)
        dont_know = gist is Gist.DONT_KNOW
        if question.kind is ClarifyKind.WHERE and question.slot in ("source", "person"):
            if dont_know:
                return self.check_and_plan(pending.frames, asked_where=True)
            if question.slot == "person":
                return self._answer_person_place(text, pending, lexicon)
        if question.kind is ClarifyKind.WHAT and question.candidates:
            # "the red cup or the blue cup?": "the red one", "blue"
            chosen = with_quality_chosen(
                pending.frames, question.frame or 0, question.candidates, answers.words_of(text)
            )
            if chosen is not None:
                return self.check_and_plan(chosen, pending.asked_where)
        return self._answer_slot(text, pending, lexicon)

    def _answer_which(self, text: str, pending: _Pending, lexicon: Lexicon) -> Reply | None:
        if looks_like_command(text, lexicon):
            return None
        choice = pick(text, pending.choices, lexicon, self._last_choice)
        if choice is None:
            return self._ask(
                pending.frames, reworded(pending.question), pending.choices, pending.asked_where
            )
        self._last_choice = (choice, pending.choices)
        index, slot = pending.question.frame or 0, pending.question.slot or "goal"
        frames = fill_slot(pending.frames, index, slot, choice)
        return self.check_and_plan(frames, pending.asked_where)

    def _answer_who(
        self, text: str, gist: Gist, pending: _Pending, lexicon: Lexicon
    ) -> Reply | None:
        name = pending.question.about or ""
        if gist in (Gist.DONT_KNOW, Gist.NO):
            self.pending = None
            return Reply(f"Then I can't find {name.capitalize()}, sorry.", ReplyKind.CANNOT)
        if looks_like_command(text, lexicon):
            return None
        place = answers.first_place(text, lexicon)
        person = introduce_person(self.kb, name, answers.gender_in(text), place)
        return self.check_and_plan(rename(pending.frames, name, person.id), pending.asked_where)

    def _answer_person_place(
        self, text: str, pending: _Pending, lexicon: Lexicon
    ) -> Reply | None:
        """Take "he is in the kitchen" as an assumption about the person asked about."""
        place = answers.first_place(text, lexicon)
        person = pending.question.about
        if place is None or person is None:
            if looks_like_command(text, lexicon):
                return None
            return self._ask(pending.frames, reworded(pending.question), (), True)
        assume_place(self.kb, person, place, person=True)
        return self.check_and_plan(pending.frames, asked_where=True)

    def _answer_slot(self, text: str, pending: _Pending, lexicon: Lexicon) -> Reply | None:
        """Fill the slot a WHERE / WHAT / pronoun question is about with the phrase said."""
        question = pending.question
        wants_place = question.kind is ClarifyKind.WHERE
        wants_person = question.kind is ClarifyKind.WHO
        for phrase in answers.known_phrases(text, lexicon):
            top = phrase.sense.top
            fits = (
                top in ("room", "furniture")
                if wants_place
                else top == "human"
                if wants_person
                else top == "object"
            )
            if not fits:
                continue
            extra = phrase_modifiers(phrase.sense.name, phrase)
            frames = fill_slot(
                pending.frames,
                question.frame or 0,
                question.slot or "object",
                phrase.sense.name,
                extra,
            )
            if question.slot == "source" and question.about:
                frames = source_for_all(frames, question.about, phrase.sense.name)
            return self.check_and_plan(frames, asked_where=True)
        if looks_like_command(text, lexicon):
            return None
        return self._ask(pending.frames, reworded(question), pending.choices, pending.asked_where)

    # -- corrections and knowledge ---------------------------------------------

    def _correct(self, text: str, lexicon: Lexicon) -> Reply | None:
        """Return the replanned task after "no, the other cup" / "no, the dining table"."""
        fix = correct(text, self.last_frames, lexicon, self._last_choice)
        if fix is None:
            return None
        if fix.refused is not None:
            return Reply(fix.refused, ReplyKind.CANNOT)
        if fix.frames is not None:
            if fix.chosen is not None and self._last_choice is not None:
                self._last_choice = (fix.chosen, self._last_choice[1])
            return self.check_and_plan(fix.frames, asked_where=True)
        snapshot = self.kb.snapshot()
        entity = snapshot.entities.get(fix.chosen or "")
        for index, frame in enumerate(self.last_frames):
            for slot in ("object", "source", "goal"):
                if entity is not None and getattr(frame, slot) == entity.id:
                    return self._ask_which(
                        self.last_frames, index, slot, entity.type, fix.remaining, snapshot, True
                    )
        return None

    def _learn(self, statement: Statement) -> Reply:
        """Return the acknowledgement of "the coke is in the kitchen" (assumptions, TOLD);
        a command said with the facts ("give Lisa a cup, she is in the bedroom") runs."""
        lesson = learn(self.kb, statement)
        remember(self.discourse, lesson, self.kb.snapshot())
        said = lesson_text(lesson)
        if statement.rest:
            reply = self._command(statement.rest, self.lexicon())
            return replace(reply, text=f"{said} {reply.text}".strip())
        if not lesson.learned:
            text = said or "I can only remember where things and people are."
            return Reply(text, ReplyKind.CANNOT)
        pending = self.pending
        if pending is not None and pending.question.kind is ClarifyKind.WHERE:
            for learned in lesson.learned:
                if pending.question.about not in (learned.about, *learned.ids):
                    continue
                if pending.question.slot == "person":
                    return self.check_and_plan(pending.frames, asked_where=True)
                if learned.place is not None:
                    frames = source_for_all(pending.frames, learned.about, learned.place)
                    return self.check_and_plan(frames, asked_where=True)
        return Reply(said, ReplyKind.ACK)
