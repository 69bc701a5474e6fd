"""The turn-based dialogue manager (paper section VI, "parameters ... will be confirmed").

Each user line gets one Reply. Before planning, the frames are checked against what
the KB knows: a place or person named by its kind that fits several entities gets
"Which table: ...?", an unknown name "Who is Lisa?"; the answer rewrites the frames.
Nothing else is asked: a thing or person the robot knows nowhere is searched for at
the likeliest places, as the paper does (Algorithm 1, Scenario 1), and the reply says
where it looks first. A hint that comes later ("it's in the cupboard", "try the
bedroom") is a told assumption that outranks the guess, and the task is replanned
with it. Statements of where things are become assumptions (Source.TOLD). No Textual
here: the app and the replay both drive this.

A reply that is not an answer is not taken as one: with no question pending, "go to
the bedroom" after "pick up a pepsi" is a new command that replaces the task (the
understander joins it to the task when the person says "and" or "then").
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

from asp.goals import GoalError
from asp.held_by_others import held_by_others
from asp.planner import Planner
from asp.request import problem_for
from asp.view import KnowledgeView, spoken
from chatbot.dialogue_acts.confirmations import confirms
from chatbot.dialogue_acts.ellipsis import with_nouns_restored
from chatbot.dialogue_acts.fragments import adds_to_task
from chatbot.dialogue_acts.interruptions import is_resume, without_instead
from chatbot.dialogue_acts.remarks import (
    asks_nothing,
    command_text,
    only_chat,
    pieces_of,
    remarks_in,
    telling,
)
from chatbot.dialogue_acts.turns import Pending, TurnActs
from chatbot.nlu import answers
from chatbot.nlu.answers import Gist
from chatbot.nlu.caveats import caveat_text
from chatbot.nlu.checks import (
    Hint,
    Sought,
    after_task,
    extends_task,
    frame_of,
    guessed_places,
    is_name,
    looks_like_command,
    phrase_modifiers,
    pick,
    place_hint,
    qualities_of,
    reworded,
    says_then_first,
    sentence,
    vague_referent,
)
from chatbot.nlu.coref import Discourse
from chatbot.nlu.corrections import correct
from chatbot.nlu.describe import (
    choice_labels,
    describe_frames,
    looking_text,
    name_phrase,
    or_and_list,
    place_words,
)
from chatbot.nlu.new_kinds import new_kinds_text
from chatbot.nlu.reply import Reply, ReplyKind
from chatbot.nlu.rewrite import fill_slot, is_negated, rename, with_quality_chosen
from chatbot.nlu.spelling import correction_text
from chatbot.nlu.statements import Statement, note_mentions, statement_of
from chatbot.nlu.teach import (
    introduce_person,
    learn,
    lesson_text,
    remember,
    tell_where_to_look,
    welcome_newcomers,
)
from chatbot.nlu.understand import Parser, Understander, Understanding
from chatbot.nlu.wording import Clarify, ClarifyKind, unread_text
from kb.facts import FactError, Pred
from kb.frames import Attr, Frame, FrameError
from kb.lexicon import Lexicon
from kb.snapshot import KnowledgeSnapshot
from kb.store import KnowledgeBase

__all__ = ["Dialogue", "Reply", "ReplyKind"]


class Dialogue(TurnActs):
    """One conversation: a KB to read and teach, a parser, a planner, pronoun memory."""

    def __init__(
        self, kb: KnowledgeBase, parser: Parser, planner: Planner, *, confirm: bool = False
    ) -> None:
        self.kb = kb
        self.parser = parser
        self.planner = planner
        self.confirm = confirm
        self.discourse = Discourse()
        self.pending: Pending | None = None
        self.last_frames: tuple[Frame, ...] = ()
        self._last_choice: tuple[str, tuple[str, ...]] | None = None
        self.caveat = ""
        """What the command asked that the robot cannot judge, said with its plan."""
        self.sought: tuple[Sought, ...] = ()
        """What the task planned last looks for at guessed places (a hint may steer it)."""
        self.stopped: tuple[Frame, ...] = ()
        """The task stopped or cancelled last, for "carry on"."""
        self.stop_asked = False
        """The line handled last asked to stop the running task (a caller stops it)."""

    def reset(self) -> None:
        """Forget the conversation: the question asked, the task, the mentions."""
        self.pending, self.last_frames, self._last_choice = None, (), None
        self.caveat, self.sought, self.stopped = "", (), ()
        self.discourse.forget()

    def _act(self, cleaned: str, *, correcting: bool = False, remarks_off: bool = False) -> Reply:
        """Return the reply to a line with no lead-in and no small talk.

        ``remarks_off``: the line is what was left of one once its remarks were taken off.
        """
        gist = answers.gist(cleaned)
        if gist is Gist.CANCEL:
            had_task = self.pending is not None or bool(self.last_frames)
            if not had_task and not self.stopped:
                return Reply("OK.", ReplyKind.ACK)  # "never mind" with nothing to drop
            self._stop()
            if answers.words_of(cleaned)[:1] in (["stop"], ["halt"], ["abort"]):
                return Reply("OK, I'll stop.", ReplyKind.CANCELLED)
            return Reply("OK, I won't do it." if had_task else "OK.", ReplyKind.CANCELLED)
        if gist is Gist.WHY:
            return Reply("Let me explain what I am doing.", ReplyKind.EXPLAIN)
        if is_resume(cleaned) and self.stopped and self.pending is None:
            frames, self.stopped = self.stopped, ()
            return self.check_and_plan(frames)
        lexicon = self.lexicon()
        chat = pieces_of(cleaned, lexicon) if self.pending is not None else ()
        if gist is Gist.OTHER and only_chat(chat):
            # "hmm, let me think" to "Which book?": the question stays open, asked again
            return self._remark(chat, lexicon)
        if self.pending is not None and not remarks_off:  # the whole line was no answer
            reply = self._answer(cleaned, gist, lexicon)
            if reply is not None:
                return reply
        if self.pending is None and confirms(cleaned, self.last_frames, lexicon,
                                             self.kb.snapshot()):
            what = describe_frames(self.last_frames, spoken(self.kb.snapshot()))
            return Reply(f"Right, I will {what}.", ReplyKind.ACK, frames=self.last_frames)
        if self.last_frames and (correcting or answers.is_correction(cleaned)):
            # "no, on the bed" after "put the cup on the desk" moves the goal, not the search
            reply = self._edit(cleaned, lexicon, correcting, only_places_held=True)
            if reply is not None:
                return reply
        hint = place_hint(cleaned, lexicon, self.sought) if self.last_frames else None
        if hint is not None and hint.sought:
            return self._take_hint(hint)
        if gist is Gist.DONT_KNOW and self.sought:
            # "I don't know" to "I'll look on the kitchen table first": the search goes on
            return Reply("OK, I'll try the likeliest places.", ReplyKind.ACK)
        if gist is Gist.YES:
            return Reply("Yes? Tell me what to do.", ReplyKind.ACK)
        if gist is Gist.NO:
            return Reply("OK.", ReplyKind.ACK)
        if self.last_frames:
            reply = self._edit(cleaned, lexicon, correcting) or self._edit_then(cleaned, lexicon)
            if reply is not None:
                return reply
        if answers.is_correction(cleaned) and self.last_frames:
            reply = self._correct(cleaned, lexicon)
            if reply is not None:
                return reply
        statement = statement_of(cleaned, lexicon, self.discourse)
        if statement is not None:
            return self._learn(statement)
        pieces = pieces_of(cleaned, lexicon)
        if asks_nothing(pieces):
            return self._remark(pieces, lexicon)
        asked = command_text(cleaned, pieces)
        if remarks_in(pieces) and asked and not remarks_off:
            for piece in telling(pieces):  # "James looks tired, get him a coke"
                note_mentions(piece.text, lexicon, self.discourse)
            # "I think Mary was watching TV, so try the lounge": a hint, read as one
            return self._act(asked, correcting=correcting, remarks_off=True)
        return self._command(asked, lexicon)

    def lexicon(self) -> Lexicon:
        """Return the lexicon of what the KB knows now (it learns names as we talk)."""
        return Lexicon.from_snapshot(self.kb.snapshot())

    # -- commands --------------------------------------------------------------

    def _command(self, text: str, lexicon: Lexicon) -> Reply:
        text = without_instead(text)  # a new command replaces the task anyway
        text = with_nouns_restored(text, self.discourse, lexicon)
        understanding = Understander(self.parser, lexicon).understand(text, self.discourse)
        extends = extends_task(text) or adds_to_task(text)
        if extends and self.last_frames and understanding.error is None:
            understanding = after_task(
                understanding, self.last_frames, ordered=says_then_first(text)
            )
        reply = self._understood(understanding)
        # what no frame used is named back with whatever the robot does about the rest
        note = unread_text(understanding.unread)
        return replace(reply, text=f"{note} {reply.text}") if note else reply

    def _understood(self, understanding: Understanding) -> Reply:
        if understanding.error is not None:
            return Reply(understanding.error, ReplyKind.CANNOT)
        said = (
            correction_text(understanding.corrections),
            caveat_text(understanding.unjudged),
            new_kinds_text(understanding.new_kinds),
        )
        self.caveat = " ".join(filter(None, said))
        frames = understanding.frames
        negated = tuple(f for f in frames if is_negated(f))
        if negated and len(negated) == len(frames):
            return self._refrain(negated)
        frames = tuple(f for f in frames if not is_negated(f))
        frames = welcome_newcomers(
            self.kb, frames, understanding.strangers, understanding.new_kinds
        )
        if understanding.clarify is not None:
            return self._ask(frames, understanding.clarify)
        return self.check_and_plan(frames)

    def check_and_plan(self, frames: tuple[Frame, ...]) -> Reply:
        """Return a question about the frames if the KB cannot settle them, else the plan.

        Only a reference that fits several known things is asked about: what the robot
        knows nowhere is searched for (the plan assumes it at the likeliest place).
        """
        snapshot = self.kb.snapshot()
        which = vague_referent(frames, snapshot)
        if which is not None:
            index, slot, name, options = which
            if len(options) == 1:
                return self.check_and_plan(fill_slot(frames, index, slot, options[0]))
            if not options:
                return Reply(f"I don't know any {name.replace('_', ' ')} here.", ReplyKind.CANNOT)
            return self._ask_which(frames, index, slot, name, options, snapshot)
        if self.confirm and (self.pending is None or self.pending.question.kind != "confirm"):
            question = Clarify(
                f"Shall I {describe_frames(frames, spoken(snapshot))}?", ClarifyKind.CONFIRM
            )
            return self._ask(frames, question)
        return self._plan(frames, snapshot)

    def _plan(self, frames: tuple[Frame, ...], snapshot: KnowledgeSnapshot) -> Reply:
        self.pending = None
        self.last_frames, self.sought = frames, ()
        try:
            problem = problem_for(frames, snapshot)
            held = held_by_others(problem.goal, snapshot, frames)  # who has what (issue 14)
            if held.refusal:
                kind = ReplyKind.ACK if held.answers_only else ReplyKind.CANNOT
                return Reply(held.refusal, kind, frames=frames)
            result = self.planner.plan(problem)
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
        what = describe_frames(frames, spoken(snapshot))
        if result.solved:
            guesses = guessed_places(problem, result)
            self.sought = tuple(sought for sought, _ in guesses)
            looking = looking_text(
                [(s.name, s.person, s.count, p) for s, p in guesses if not held.covers(s.name)],
                frames,
                snapshot,
            )
            mine = held.looking({s.name: p for s, p in guesses})
            text = " ".join(filter(None, (f"OK, I will {what}.", mine, looking, self.caveat)))
            return Reply(text, ReplyKind.PLAN, frames=frames, plan=result, goal=problem.goal)
        reason = result.explanation or f"the planner says {result.status.value}"
        return Reply(f"I can't {what}: {reason}", ReplyKind.CANNOT, frames=frames)

    def _refrain(self, negated: tuple[Frame, ...]) -> Reply:
        entities = spoken(self.kb.snapshot())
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
    ) -> Reply:
        self.pending = Pending(frames, question, choices)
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
    ) -> Reply:
        labels = choice_labels(options, spoken(snapshot))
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
        return self._ask(frames, question, tuple(options))

    def _ask_goal_candidates(
        self, frames: tuple[Frame, ...], error: GoalError, snapshot: KnowledgeSnapshot
    ) -> Reply:
        for index, frame in enumerate(frames):
            for slot in ("object", "source", "goal"):
                name = getattr(frame, slot)
                if name in snapshot.types and name not in snapshot.entities:
                    options = tuple(c for c in error.candidates if snapshot.is_a(c, name))
                    if options:
                        return self._ask_which(frames, index, slot, name, options, snapshot)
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
        if question.kind is ClarifyKind.WHAT and question.candidates:
            # "the red cup or the blue cup?": "the red one", "blue"
            chosen = with_quality_chosen(
                pending.frames, question.frame or 0, question.candidates, answers.words_of(text)
            )
            if chosen is not None:
                return self.check_and_plan(chosen)
        return self._answer_slot(text, pending, lexicon)

    def _answer_which(self, text: str, pending: Pending, lexicon: Lexicon) -> Reply | None:
        if looks_like_command(text, lexicon):
            return None
        view = KnowledgeView(self.kb.snapshot())
        described = [_told_apart(view, c) for c in pending.choices]
        choice = pick(text, pending.choices, lexicon, self._last_choice, described)
        if choice is None:
            return self._ask(pending.frames, reworded(pending.question), pending.choices)
        self._last_choice = (choice, pending.choices)
        index, slot = pending.question.frame or 0, pending.question.slot or "goal"
        frames = fill_slot(pending.frames, index, slot, choice)
        return self.check_and_plan(frames)

    def _answer_who(
        self, text: str, gist: Gist, pending: Pending, lexicon: Lexicon
    ) -> Reply | None:
        name = pending.question.about or ""
        if gist in (Gist.DONT_KNOW, Gist.NO):
            self.pending = None
            return Reply(f"Then I can't find {name.capitalize()}, sorry.", ReplyKind.CANNOT)
        if looks_like_command(text, lexicon):
            return None
        place = answers.first_place(text, lexicon)
        person = introduce_person(self.kb, name, answers.gender_in(text), place)
        return self.check_and_plan(rename(pending.frames, name, person.id))

    def _answer_slot(self, text: str, pending: Pending, lexicon: Lexicon) -> Reply | None:
        """Fill the slot a WHERE / WHAT / pronoun question is about with the phrase said."""
        question = pending.question
        if looks_like_command(text, lexicon, after_first=True):
            return None  # "Which books do you have? Whatever. Bring James a pepsi."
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
            return self.check_and_plan(frames)
        if looks_like_command(text, lexicon):
            return None
        return self._ask(pending.frames, reworded(question), pending.choices)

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
            return self.check_and_plan(fix.frames)
        snapshot = self.kb.snapshot()
        entity = snapshot.entities.get(fix.chosen or "")
        for index, frame in enumerate(self.last_frames):
            for slot in ("object", "source", "goal"):
                if entity is not None and getattr(frame, slot) == entity.id:
                    return self._ask_which(
                        self.last_frames, index, slot, entity.type, fix.remaining, snapshot
                    )
        return None

    def _learn(self, statement: Statement) -> Reply:
        """Return the acknowledgement of "the coke is in the kitchen" (assumptions, TOLD);
        a command said with the facts ("give Lisa a cup, she is in the bedroom") runs."""
        lesson = learn(self.kb, statement)
        remember(self.discourse, lesson, self.kb.snapshot())
        said = lesson_text(lesson)
        lexicon = self.lexicon()
        rest = pieces_of(statement.rest, lexicon) if statement.rest else ()
        for piece in telling(rest):  # "she's staying with us": said, nothing asked
            note_mentions(piece.text, lexicon, self.discourse)
        if rest and not asks_nothing(rest):
            reply = self._command(command_text(statement.rest, rest), lexicon)
            return replace(reply, text=f"{said} {reply.text}".strip())
        if not lesson.learned:
            return Reply(said or "I can only remember where things and people are.",
                         ReplyKind.CANNOT)
        return Reply(said, ReplyKind.ACK)

    def _take_hint(self, hint: Hint) -> Reply:
        """Return the acknowledgement of "it's in the cupboard" while the task searches.

        The hint becomes a told assumption (it outranks the planner's guess). It is
        knowledge, so the reply is an ACK, and it carries the task's frames: a caller
        running the task replans it with the hint (chatbot/engine.py).
        """
        snapshot = self.kb.snapshot()
        for sought in hint.sought:
            qualities = qualities_of(sought.name, self.last_frames, snapshot)
            tell_where_to_look(
                self.kb, sought.name, sought.person, sought.count, hint.place, qualities
            )
        whom = or_and_list(
            [
                name_phrase(s.name, snapshot.entities, frame_of(s.name, self.last_frames))
                for s in hint.sought
            ],
            "and",
        )
        where = place_words(hint.place.name, hint.preposition, snapshot)
        said = f"look for {whom} {where} first"
        if hint.fallback:
            said = f"also look for {whom} {where}"
        return Reply(f"OK, I'll {said}.", ReplyKind.ACK, frames=self.last_frames)


def _told_apart(view: KnowledgeView, choice: str) -> str:
    """Return a choice's label with its known colour and size ("Mary's book green small"):
    "the green one" picks Mary's book, which the question named by its owner."""
    qualities = (
        str(f.args[1])
        for pred in (Pred.COLOUR, Pred.SIZE)
        for f in (*view.believed(pred, choice), *view.assumed(pred, choice))
    )
    return " ".join((view.label(choice), *qualities))
