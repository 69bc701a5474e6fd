"""Knowledge and corrections: "the coke is in the kitchen", "it's in the cupboard",
"no, the other cup". Statements become told assumptions (Source.TOLD) that outrank
the planner's guess; a correction replans the task.
"""

from __future__ import annotations

from dataclasses import replace

from chatbot.dialogue_acts.question_answers import AnswerActs
from chatbot.dialogue_acts.remarks import asks_nothing, command_text, pieces_of, telling
from chatbot.nlu.checks import Hint, frame_of, go_on_lead, qualities_of
from chatbot.nlu.corrections import correct
from chatbot.nlu.describe import name_phrase, or_and_list, place_words
from chatbot.nlu.reply import Reply, ReplyKind
from chatbot.nlu.statements import Statement, note_mentions
from chatbot.nlu.teach import learn, lesson_text, remember, tell_where_to_look
from kb.lexicon import Lexicon
from kb.snapshot import KnowledgeSnapshot


class KnowledgeActs(AnswerActs):
    """What the person tells or corrects, taken into the KB and the task."""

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

    def _learn(self, statement: Statement, lead: tuple[str, ...] = ()) -> Reply:
        """Return the acknowledgement of "the coke is in the kitchen" (assumptions, TOLD);
        a command said with the facts ("give Lisa a cup, she is in the bedroom") runs,
        as more of the task where the line opened so (``lead``: "and the red one is
        Alex's, take it to him")."""
        lesson = learn(self.kb, statement)
        self.told = bool(lesson.learned) and not statement.rest
        self.told_things = tuple(dict.fromkeys(
            f.thing.sense.name if f.thing is not None else f.unknown or ""
            for f in statement.facts if f.thing is not None or f.unknown))
        remember(self.discourse, lesson, self.kb.snapshot())
        said = lesson_text(lesson)
        lexicon = self.lexicon()
        rest = pieces_of(statement.rest, lexicon) if statement.rest else ()
        for piece in telling(rest):  # "she's staying with us": said, nothing asked
            note_mentions(piece.text, lexicon, self.discourse)
        if rest and not asks_nothing(rest):
            command = command_text(statement.rest, rest)
            if lead and not go_on_lead(command):
                command = f"{' '.join(lead)} {command}"
            reply = self._command(command, lexicon)
            return replace(reply, text=f"{said} {reply.text}".strip())
        if not lesson.learned and _places_unknown(statement, self.kb.snapshot()):
            # "the bowl's in the sink" in a house with no sink: a fact heard, answered
            # plainly (nothing was asked of the robot that it failed to do)
            return Reply(said, ReplyKind.ACK)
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


def _places_unknown(statement: Statement, snapshot: KnowledgeSnapshot) -> bool:
    """Return True when every fact names a kind of place the house has none of."""
    places = [told.place for told in statement.facts]
    return bool(places) and all(
        place is not None and not place.is_entity and not snapshot.of_type(place.name)
        for place in places
    )
