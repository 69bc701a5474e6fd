"""The turn-based dialogue manager (paper section VI, "parameters ... will be confirmed").

Each user line gets one Reply. Before planning, the frames are checked against what
the KB knows: a place or person named by its kind that fits several entities gets
"Which table: ...?", an unknown name "Who is Lisa?"; the answer rewrites the frames.
Nothing else is asked: a thing or person the robot knows nowhere is searched for at
the likeliest places, as the paper does (Algorithm 1, Scenario 1), and the reply says
where it looks first. A hint that comes later ("it's in the cupboard", "try the
bedroom") is a told assumption that outranks the guess, and the task is replanned
with it. Statements of where things are become assumptions (Source.TOLD). No Textual
here: the app and the replay both drive this. The acts live in chatbot/dialogue_acts/:
turns.py (the front of a turn), commands.py, question_answers.py, knowledge.py.

A reply that is not an answer is not taken as one: with no question pending, "go to
the bedroom" after "pick up a pepsi" is a new command that replaces the task (the
understander joins it to the task when the person says "and" or "then").
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import replace

from asp.planner import Planner
from asp.view import spoken
from chatbot.dialogue_acts.confirmations import confirms
from chatbot.dialogue_acts.ellipsis import last_kind
from chatbot.dialogue_acts.fragments import adds_to_task
from chatbot.dialogue_acts.interruptions import is_resume, resumed_but
from chatbot.dialogue_acts.knowledge import KnowledgeActs
from chatbot.dialogue_acts.knowledge_questions import where_answer
from chatbot.dialogue_acts.ordinals import names_task_things, with_task_things_named
from chatbot.dialogue_acts.other_one import (
    names_the_other,
    other_one,
    placed_choice,
    with_other_thing_named,
)
from chatbot.dialogue_acts.parting import part_sent_elsewhere
from chatbot.dialogue_acts.remarks import (
    Piece,
    Shape,
    asks_nothing,
    command_text,
    only_chat,
    pieces_of,
    remarks_in,
    telling,
)
from chatbot.dialogue_acts.turns import Pending
from chatbot.nlu import answers
from chatbot.nlu.answers import Gist
from chatbot.nlu.checks import Sought, go_on_lead, place_hint
from chatbot.nlu.coref import Discourse, Role
from chatbot.nlu.describe import describe_frames
from chatbot.nlu.either import kind_of_either, one_of_kind, or_else
from chatbot.nlu.mentions import Mention, MentionKind
from chatbot.nlu.reply import Reply, ReplyKind
from chatbot.nlu.rewrite import fill_slot
from chatbot.nlu.statements import Statement, note_mentions, statement_of
from chatbot.nlu.understand import Parser
from chatbot.nlu.wording import Clarify, ClarifyKind
from kb.facts import Pred
from kb.frames import Action, Frame
from kb.lexicon import Lexicon
from kb.lexicon_words import NEED_WORDS
from kb.store import KnowledgeBase

__all__ = ["Dialogue", "Reply", "ReplyKind"]

_MORE_TOLD = re.compile(r"^(?:and|also|plus|oh and)\s+(?=(?:a|an|the|some|two|three|my|\d+)\b)",
                        re.IGNORECASE)


_WHERE_ASKED = re.compile(
    r"^(?:(?:hold on|cheers|ok|so|and|oh|um|btw)\s+)*(?:where\s+(?:is|are|'s)|where's)\b")
_WANTS_WHOSE = re.compile(
    r"(?P<wish>\b(?:wants?|needs?|would\s+like|'d\s+like)|\b(?:bring|get|fetch|grab|hand|give|"
    r"pass|take)(?:\s+(?:me|us|him|her|them|(?-i:[A-Z][a-z]+)))?)\s+"
    r"(?P<whose>hers|his|theirs|mine|yours|ours)"
    # "his" is also said before a noun ("bring him his book"): only a possessive alone
    r"(?=\s*(?:[,.!?]|$)|\s+(?:too|as\s+well|please|now|and|then|first|instead|back)\b)",
    re.IGNORECASE)
_POSSESSIVE = {"hers": "her", "his": "his", "theirs": "their", "mine": "my", "yours": "your",
               "ours": "our"}
_WHOEVER = re.compile(
    r"\bwhoever(?:'s|\s+is)\s+(?:in|at)\s+the\s+(?P<room>[a-z]+(?:\s+[a-z]+)?)"
    r"(?=\s*(?:[,.!?]|$|\s+(?:now|right|and|then|a|an|the|some|two|three|my|your)\b))",
    re.IGNORECASE)


# a request said as a remark or a fact (what chatbot/nlu/idioms.py and verbless_orders.py
# read as one)
_IN_OTHER_WORDS = re.compile(
    r"\b(?:is|are|'s|'re|been|keeps?|kept)\s+(?:asking|begging|looking|hoping)\s+(?:me\s+|you\s+)?"
    r"for\b|\bit\s*(?:would|'d)\s+be\s+(?:nice|great|good|lovely|handy)\s+to\s+have\b|"
    r"^\s*(?:someone|somebody)\s+(?:should|needs\s+to|has\s+to|must|ought\s+to|could)\b|"
    r"\b(?:belongs|should\s+go|needs\s+to\s+go|has\s+to\s+go)\s+(?:back\s+)?(?:on|onto|in|"
    r"into|to)\b|\b(?:says|said|told\s+me|mentioned)\s+(?:that\s+)?(?:he|she|they)\s+(?:wants|"
    r"needs|would\s+like|'d\s+like)\b|"
    rf"'s\s+(?:so\s+|very\s+|really\s+)?(?:{'|'.join(NEED_WORDS)})\b", re.IGNORECASE)


class Dialogue(KnowledgeActs):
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
        self.told = False
        """The line handled last told where things are: "and a pillow on the bed" goes on."""
        self.told_before = False
        """``told`` of the line before the one being handled."""
        self.told_things: tuple[str, ...] = ()
        """The kinds of the things the last statement named, in the order said ("there's
        a pen on the table, a charger on the bed" ... "get me the first one")."""

    def reset(self) -> None:
        """Forget the conversation: the question asked, the task, the mentions."""
        self.pending, self.last_frames, self._last_choice = None, (), None
        self.caveat, self.sought, self.stopped = "", (), ()
        self.discourse.forget()

    def _where_answered(self, text: str, lexicon: Lexicon) -> Reply | None:
        """Return the answer to "where is X?" from what the robot knows, where it knows
        (seen or told) or a task or a question is open: a question is answered, and the
        task stays. None where the robot is idle and knows nothing of X: it goes to look."""
        words = answers.words_of(text)
        if not _WHERE_ASKED.match(" ".join(words)) or "you" in words:
            return None
        snapshot = self.kb.snapshot()
        asked = self._pronouns_named(text, snapshot)
        things = [p for p in answers.known_phrases(asked, lexicon)
                  if p.sense.top in ("object", "human")]
        if len(things) != 1:
            return None
        busy = bool(self.last_frames) or self.pending is not None
        answered = where_answer(things[0], snapshot, busy)
        if answered is None:
            return None
        said, meant = answered
        if len(meant) == 1:  # "where is the red book?" / "bring it to James": that book
            self.discourse.remember_entity(meant[0], things[0].sense.top,
                                           lexicon.gender_of(meant[0]))
        else:
            note_mentions(asked, lexicon, self.discourse)
        again = f" {self.pending.question.question}" if self.pending is not None else ""
        return Reply(f"{said}{again}", ReplyKind.ACK, frames=self.last_frames)

    def _with_remarked_hints(
        self, reply: Reply, remarks: tuple[Piece, ...], lexicon: Lexicon
    ) -> Reply:
        """Return the plan again with where a remark beside the command says to look
        ("could you grab me a coke, think there's some in the fridge"); the reply
        itself where no remark says so."""
        if reply.kind is not ReplyKind.PLAN or not self.sought:
            return reply
        hints = [place_hint(p.text, lexicon, self.sought) for p in remarks]
        told = [h for h in hints if h is not None and h.sought]
        if not told:
            return reply
        said = [self._take_hint(hint).text.removeprefix("OK, ") for hint in told]
        again = self.check_and_plan(reply.frames)
        if again.kind is not ReplyKind.PLAN:
            return again
        return replace(again, text=" ".join([again.text, *said]))

    def _called_off_with_a_reason(self, text: str) -> bool:
        """Return True for a cancel said beside remarks that ask nothing more ("oh,
        cancel the whole thing, Alex just ate"): the cancel is the whole line."""
        pieces = pieces_of(text, self.lexicon())
        cancels = [p for p in pieces if answers.gist(p.text) is Gist.CANCEL]
        rest = tuple(p for p in pieces if p not in cancels)
        return bool(cancels) and bool(rest) and asks_nothing(rest)

    def _act(self, cleaned: str, *, correcting: bool = False, remarks_off: bool = False) -> Reply:
        """Return the reply to a line with no lead-in and no small talk.

        ``remarks_off``: the line is what was left of one once its remarks were taken off.
        """
        cleaned = self._with_task_things_named(cleaned)  # "put the first one on the desk"
        cleaned = self._with_either_said(cleaned)  # "or an orange, either is fine"
        cleaned = self._with_whoever_named(cleaned)  # "then to whoever is in the study"
        cleaned = self._with_whose_thing_named(cleaned)  # "Mary wants hers too"
        cleaned = self._with_other_thing_named(cleaned)  # "and put the other one on the desk"
        gist = answers.gist(cleaned)
        if gist is Gist.OTHER and self._called_off_with_a_reason(cleaned):
            gist = Gist.CANCEL  # "cancel the whole thing, Alex just ate"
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
        change = resumed_but(cleaned) if self.stopped and self.pending is None else None
        if change is not None:  # "ok go on then but the guest room not the bedroom"
            self.last_frames, self.stopped = self.stopped, ()
            return self._edit(change, lexicon, correcting=True) or self.check_and_plan(
                self.last_frames)
        chat = pieces_of(cleaned, lexicon) if self.pending is not None else ()
        if gist is Gist.OTHER and only_chat(chat):
            # "hmm, let me think" to "Which book?": the question stays open, asked again
            return self._remark(chat, lexicon)
        where = self._where_answered(cleaned, lexicon)
        if where is not None:  # "where is she?" while bringing Mary an orange
            return where
        other = self._other_one(cleaned, lexicon)
        if other is not None:  # "no, the other one", "the one on the desk"
            return other
        if self.pending is not None and not remarks_off:  # the whole line was no answer
            reply = self._answer(cleaned, gist, lexicon)
            if reply is not None:
                return reply
        if self.pending is None and confirms(cleaned, self.last_frames, lexicon,
                                             self.kb.snapshot()):
            what = describe_frames(self.last_frames, spoken(self.kb.snapshot()))
            return Reply(f"Right, I will {what}.", ReplyKind.ACK, frames=self.last_frames)
        parted = part_sent_elsewhere(cleaned, self.last_frames, lexicon, self.discourse)
        if parted is not None and self.pending is None:  # "give one of them to Alex"
            return self.check_and_plan(parted)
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
        if gist is Gist.YES:  # "ok" to a plan said takes it as it is
            return Reply("OK." if self.last_frames else "Yes? Tell me what to do.", ReplyKind.ACK)
        if gist is Gist.NO:
            return Reply("OK.", ReplyKind.ACK)
        if self.last_frames:
            reply = self._edit(cleaned, lexicon, correcting) or self._edit_then(cleaned, lexicon)
            if reply is not None:
                return reply
        if answers.is_correction(cleaned) and self.last_frames and not adds_to_task(cleaned):
            # ("actually give another coke to Mary" is more of the task, read below)
            reply = self._correct(cleaned, lexicon)
            if reply is not None:
                return reply
        unknown = self._who_too(cleaned)
        if unknown is not None:  # "her too" with no woman spoken of: who?
            return unknown
        disguised = self._request_in_other_words(cleaned, lexicon)
        if disguised is not None:  # "James is looking for his phone"
            return disguised
        statement = statement_of(cleaned, lexicon, self.discourse)
        statement = statement or self._told_on(cleaned, lexicon)  # "and a pillow on the bed"
        if statement is not None:
            return self._learn(statement, go_on_lead(cleaned))
        pieces = pieces_of(cleaned, lexicon)
        if asks_nothing(pieces):
            return self._remark(pieces, lexicon)
        asked = command_text(cleaned, pieces)
        if remarks_in(pieces) and asked and not remarks_off:
            for piece in telling(pieces):  # "James looks tired, get him a coke"
                note_mentions(piece.text, lexicon, self.discourse)
            for piece in remarks_in(pieces):  # "(she's) left her book on my desk, take it"
                if piece.shape is Shape.CHAT and any(
                    p.sense.top == "object" for p in answers.known_phrases(piece.text, lexicon)
                ):
                    note_mentions(piece.text, lexicon, self.discourse)
            # "I think Mary was watching TV, so try the lounge": a hint, read as one
            reply = self._act(asked, correcting=correcting, remarks_off=True)
            return self._with_remarked_hints(reply, remarks_in(pieces), lexicon)
        return self._command(asked, lexicon)

    def _request_in_other_words(self, text: str, lexicon: Lexicon) -> Reply | None:
        """Return the reply to a request said as a remark or a fact ("James is looking
        for his phone", "it would be nice to have the remote here", "someone should take
        the pepsi to James", "the remote belongs on the sofa"): read as the request it
        is, where it plans or asks; None otherwise (it is taken as said)."""
        if not _IN_OTHER_WORDS.search(text):
            return None
        kept = (self.pending, self.last_frames, self.sought, self.caveat, self._last_choice,
                list(self.discourse.mentions))
        reply = self._command(text, lexicon)
        if reply.kind in (ReplyKind.PLAN, ReplyKind.QUESTION):
            return reply
        # not read as a request after all: the turn goes on as if it had not been tried
        (self.pending, self.last_frames, self.sought, self.caveat, self._last_choice,
         self.discourse.mentions[:]) = kept
        return None

    def _who_too(self, text: str) -> Reply | None:
        """Return "Who do you mean by 'her'?" for "her too" when the task has a thing to
        share and no one the pronoun fits was spoken of; None for any other line."""
        words = [w for w in answers.words_of(text) if w not in ("and", "oh", "please", "too",
                                                                "also", "as", "well")]
        last = self.last_frames[-1] if self.last_frames else None
        if len(words) != 1 or words[0] not in ("her", "him", "them") or last is None:
            return None
        if last.object is None or self.discourse.resolve(
            Mention(MentionKind.PRONOUN, words[0], 0, 0), Role.PERSON
        ) is not None:
            return None
        frames = (*self.last_frames, replace(last, goal=None, then=False))
        question = Clarify(f"Who do you mean by '{words[0]}'?", ClarifyKind.WHO, None, (),
                           len(frames) - 1, "goal")
        return self._ask(frames, question)

    def _told_on(self, text: str, lexicon: Lexicon) -> Statement | None:
        """Return "and a pillow on the guest bed" read as more of the facts told in the
        line before ("there's a blanket on the sofa"), None after anything else."""
        if not self.told_before or not _MORE_TOLD.match(text):
            return None
        return statement_of(_MORE_TOLD.sub("there's ", text, count=1), lexicon, self.discourse)

    def _last_task_kind(self) -> str | None:
        """Return the kind of the thing the task names last, None when it names none."""
        things = [f.object for f in self.last_frames if f.object and f.action is not Action.MOVE]
        if not things:
            return None
        return self.kb.snapshot().kinds().get(things[-1], things[-1])

    def _last_thing_kind(self, kinds: Mapping[str, str]) -> str | None:
        """Return the kind of the thing the conversation named last, if any."""
        last = last_kind(self.discourse)
        return None if last is None else kinds.get(last, last)

    def _with_whose_thing_named(self, text: str) -> str:
        """Return "Mary wants hers too" after a task for my book as "Mary wants her book
        too", "bring me mine" after "the red cup is mine" as "bring me my cup": a
        possessive said for a thing of the kind the task has, else the kind last named."""
        if not _WANTS_WHOSE.search(text):
            return text
        kind = self._last_task_kind() or self._last_thing_kind(self.kb.snapshot().kinds())
        if kind is None:
            return text
        return _WANTS_WHOSE.sub(
            lambda m: f"{m.group('wish')} {_POSSESSIVE[m.group('whose').lower()]} "
                      f"{kind.replace('_', ' ')}", text)

    def _with_whoever_named(self, text: str) -> str:
        """Return "whoever is in the study" as the one person the robot knows is there
        (seen or told); the text itself where it knows none or several."""
        match = _WHOEVER.search(text)
        if match is None:
            return text
        room = self.lexicon().sense(match.group("room"))
        if room is None or not room.is_entity or room.top != "room":
            return text
        snapshot = self.kb.snapshot()
        facts = snapshot.believed_facts() | snapshot.assumed_facts()
        rooms = {str(f.args[0]): str(f.args[1]) for f in facts if f.pred is Pred.IN_ROOM}
        people = {
            str(f.args[0]) for f in facts
            if snapshot.is_a(str(f.args[0]), "human") and str(f.args[0]) != snapshot.speaker
            and (f.pred is Pred.IN_ROOM and str(f.args[1]) == room.name
                 or f.pred is Pred.IS_NEAR and rooms.get(str(f.args[1])) == room.name)
        }
        if len(people) != 1:
            return text
        (person,) = people
        name = snapshot.entities[person].name or person
        return text[: match.start()] + name + text[match.end():]

    def _with_either_said(self, text: str) -> str:
        """Return "or an orange" after a task for an apple as the correction it is: "no,
        a fruit" (either will do); the text itself after anything else."""
        other = or_else(text) if self.pending is None else None
        kind = self._last_task_kind() if other is not None else None
        if other is None or kind is None:
            return text
        either = kind_of_either(kind.replace("_", " "), other, self.lexicon())
        return text if either is None else f"no, {one_of_kind(either)}"

    def _with_other_thing_named(self, text: str) -> str:
        if not names_the_other(text) or not self.last_frames:
            return text  # (the KB is read only for a line that needs it)
        return with_other_thing_named(text, self.last_frames, self.kb.snapshot())

    def _with_task_things_named(self, text: str) -> str:
        if not names_task_things(text) or self.pending is not None and self.pending.choices:
            return text  # "the first one" to "Which bed: ...?" is the first choice
        kinds = self.kb.snapshot().kinds()
        told = self.told_things if self.told_before else ()
        return with_task_things_named(text, self.last_frames, kinds,
                                      self._last_thing_kind(kinds), told)

    def _other_one(self, text: str, lexicon: Lexicon) -> Reply | None:
        snapshot = self.kb.snapshot()
        if self.pending is not None:  # "Which book?" / "the one on the desk"
            asked = self.pending.question
            chosen = placed_choice(text, self.pending.choices, lexicon, snapshot)
            if chosen is None or asked.frame is None or asked.slot is None:
                return None
            return self.check_and_plan(
                fill_slot(self.pending.frames, asked.frame, asked.slot, chosen)
            )
        if self._last_choice is not None:
            return None  # "the other one" after a choice is among that choice's options
        other = other_one(text, self.last_frames, lexicon, snapshot)
        if other is None:
            return None
        if other.frames is not None:
            chosen = other.frames[other.index].object or ""
            # "and then give it to James": "it" is the one now meant
            self.discourse.remember_entity(chosen, "object")
            return self.check_and_plan(other.frames)
        if other.options:
            return self._ask_which(
                self.last_frames, other.index, "object", other.kind, other.options, snapshot
            )
        return Reply(f"I don't know of another {other.kind.replace('_', ' ')}.",
                     ReplyKind.CANNOT)

    def lexicon(self) -> Lexicon:
        """Return the lexicon of what the KB knows now (it learns names as we talk)."""
        return Lexicon.from_snapshot(self.kb.snapshot())
