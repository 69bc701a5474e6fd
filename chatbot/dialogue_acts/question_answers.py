"""Answers to the robot's question: "the red one", "in the bedroom", "she's my sister".

A reply that is not an answer is not taken as one: each reader returns None for a
line that looks like a command of its own, and the dialogue goes on with it.
"""

from __future__ import annotations

from asp.view import KnowledgeView
from chatbot.dialogue_acts.commands import CommandActs
from chatbot.dialogue_acts.turns import Pending
from chatbot.nlu import answers
from chatbot.nlu.answers import Gist
from chatbot.nlu.checks import is_name, looks_like_command, phrase_modifiers, pick, reworded
from chatbot.nlu.reply import Reply, ReplyKind
from chatbot.nlu.rewrite import fill_slot, rename, with_quality_chosen
from chatbot.nlu.teach import introduce_person
from chatbot.nlu.wording import ClarifyKind
from kb.facts import Pred
from kb.lexicon import Lexicon


class AnswerActs(CommandActs):
    """The pending question's answer fills the slot it was about, then the task plans."""

    _last_choice: tuple[str, tuple[str, ...]] | None
    """The choice made last and its options, for "no, the other one"."""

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
        described = [f"{_told_apart(view, c)} {_room_names(view, c, lexicon)}"
                     for c in pending.choices]
        choice = pick(text, pending.choices, lexicon, self._last_choice, described)
        if choice is None:
            choice = _another_place(text, pending.choices, lexicon)
        if choice is None:
            return self._ask(pending.frames, reworded(pending.question), pending.choices)
        self._last_choice = (choice, pending.choices)
        index, slot = pending.question.frame or 0, pending.question.slot or "goal"
        frames = fill_slot(pending.frames, index, slot, choice)
        # what was chosen is what "it" says next ("the red one. and bring it here")
        types = view.snapshot.types
        entity = view.snapshot.entities.get(choice)
        if entity is not None:
            top = types.top(entity.type) if entity.type in types else None
            self.discourse.remember_entity(choice, top, lexicon.gender_of(choice))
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


def _room_names(view: KnowledgeView, choice: str, lexicon: Lexicon) -> str:
    """Return every name of the room a piece of furniture stands in ("bedroom, master
    bedroom, main bedroom"): "the main one" picks the bed in the main bedroom."""
    room = view.room_of(choice) if view.is_a(choice, "furniture") else None
    if room is None:
        return ""
    return " ".join(w for w, e in lexicon.entity_words.items() if e == room)


def _another_place(text: str, choices: tuple[str, ...], lexicon: Lexicon) -> str | None:
    """Return the one piece of furniture an answer to "which bed?" names instead of the
    choices ("the nightstand is better, put it there"); None where it names none or more."""
    tops = {lexicon.top_of(c) for c in choices}
    if tops != {"furniture"}:
        return None
    named = {p.sense.name for p in answers.known_phrases(text, lexicon)
             if p.sense.is_entity and p.sense.top == "furniture"}
    return named.pop() if len(named) == 1 else None


def _told_apart(view: KnowledgeView, choice: str) -> str:
    """Return a choice's label with its known colour and size ("Mary's book green small"):
    "the green one" picks Mary's book, which the question named by its owner."""
    qualities = (
        str(f.args[1])
        for pred in (Pred.COLOUR, Pred.SIZE)
        for f in (*view.believed(pred, choice), *view.assumed(pred, choice))
    )
    return " ".join((view.label(choice), *qualities))
