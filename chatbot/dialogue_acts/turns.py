"""The front of a turn: small talk, lead-ins, and fragments that edit the task.

The dialogue manager (chatbot/dialogue.py) answers questions, takes knowledge and
plans commands; before it does, a line is read here for what is no command of its
own: "thanks", "stop, bring me a beer instead", "no, not James, Mary", "Mary too".
"""

from __future__ import annotations

import re
from abc import abstractmethod
from dataclasses import dataclass, replace

from asp.view import spoken
from chatbot.dialogue_acts.dropping import (
    done_already,
    dropping_of,
    finished_part,
    first_of,
    frames_about,
    put_first,
)
from chatbot.dialogue_acts.edits import edited, replaces_a_place
from chatbot.dialogue_acts.fragments import (
    adds_to_task,
    read_fragment,
    remember_fragment,
    with_qualities_joined,
)
from chatbot.dialogue_acts.interruptions import (
    Interruption,
    interruption_of,
    small_talk_first,
    stays_put,
)
from chatbot.dialogue_acts.knowledge_questions import knowledge_answer
from chatbot.dialogue_acts.remark_replies import remark_reply
from chatbot.dialogue_acts.remarks import Piece, Shape, telling
from chatbot.dialogue_acts.rephrase import in_dialogue_words
from chatbot.dialogue_acts.small_talk import (
    answer_to,
    person_remarked_on,
    said_before,
    small_talk,
)
from chatbot.nlu import answers
from chatbot.nlu.answers import Gist
from chatbot.nlu.checks import (
    Sought,
    extends_task,
    only_going_on,
    only_leading_first,
    says_then_first,
)
from chatbot.nlu.coref import Discourse
from chatbot.nlu.describe import describe_frames
from chatbot.nlu.reply import Reply, ReplyKind
from chatbot.nlu.statements import note_mentions, statement_of
from chatbot.nlu.understand import clean_text
from chatbot.nlu.wording import CAPABILITIES, Clarify
from kb.errors import KnowledgeBaseError
from kb.frames import Frame
from kb.lexicon import Lexicon, verb_action
from kb.snapshot import KnowledgeSnapshot
from kb.store import KnowledgeBase

_SENTENCE_END = re.compile(r"(?<=[.!?])\s+")
_SERVICES = frozenset({"weather", "forecast", "time", "date", "news", "joke", "jokes",
                       "temperature", "score", "scores", "traffic"})
"""What people ask a home assistant to tell them, which this robot cannot."""
_PERSON_PRONOUN = re.compile(r"\b(?:she|he)\b", re.IGNORECASE)
_SAID_OF_THE_ANSWER = re.compile(r"\b(?:it|them|there|that|this|one|ones)\b", re.IGNORECASE)
_ANSWER_THEN_COMMAND = re.compile(
    r"^(?P<answer>[^,;]+)[,;]\s*(?:(?:and|also|oh|plus|then|but)\s+)*"
    r"(?P<command>(?:please\s+|could\s+you\s+|can\s+you\s+)?(?P<verb>[A-Za-z]+)\b.*)$",
    re.IGNORECASE | re.DOTALL,
)


_BARE_ACKS = frozenset({"OK.", "I see.", "Right."})


@dataclass(frozen=True)
class Pending:
    """A task waiting for an answer."""

    frames: tuple[Frame, ...]
    question: Clarify
    choices: tuple[str, ...] = ()


class TurnActs:
    """What a turn is before it is a command: the dialogue manager's front door."""

    kb: KnowledgeBase
    discourse: Discourse
    pending: Pending | None
    last_frames: tuple[Frame, ...]
    sought: tuple[Sought, ...]
    stopped: tuple[Frame, ...]
    """The task stopped or cancelled last, for "carry on"."""
    stop_asked: bool
    """The line handled last asked to stop the running task (a caller stops it)."""
    told: bool = False
    """The line handled last told where things are (chatbot/dialogue.py reads it on)."""
    told_before: bool = False
    finished: tuple[Frame, ...] = ()
    """The frames of the task that reached its goal last (the session that runs tasks
    says so): dropping a part of it changes nothing (dialogue_acts/dropping.py)."""

    @abstractmethod
    def _act(self, cleaned: str, *, correcting: bool = False) -> Reply:
        """Return the reply to a line with no lead-in and no small talk."""

    @abstractmethod
    def lexicon(self) -> Lexicon:
        """Return the lexicon of what the KB knows now."""

    @abstractmethod
    def check_and_plan(self, frames: tuple[Frame, ...]) -> Reply:
        """Return a question about the frames, or their plan."""

    def handle(self, text: str) -> Reply:
        """Return the reply to one user line; what the KB refuses to store is said as
        the reason, and the conversation goes on (the KB writes nothing in part)."""
        try:
            return self._handle(text)
        except KnowledgeBaseError as error:
            return Reply(f"I couldn't take that in: {error}. Nothing was changed.",
                         ReplyKind.CANNOT)

    def _handle(self, text: str) -> Reply:
        self.stop_asked = False
        self.told_before, self.told = self.told, False  # _learn tells the next line
        cleaned = in_dialogue_words(clean_text(text)) if isinstance(text, str) else ""
        if not cleaned:
            return Reply("I didn't catch that. Tell me what to do.", ReplyKind.CANNOT)
        chat = small_talk(cleaned)
        if chat is not None and not self._answers_yes_or_no(cleaned):
            # "thanks" while a question is open leaves it open, and asks it again
            asked = f" {self.pending.question.question}" if self.pending is not None else ""
            return Reply(f"{answer_to(chat)}{asked}", ReplyKind.ACK)
        apart = self._fragments_apart(cleaned)
        if apart is not None:
            return apart
        dropped = self._dropped(cleaned) or self._reordered(cleaned)
        if dropped is not None:
            return dropped
        interruption = interruption_of(cleaned)
        if interruption is not None:
            return self._interrupted(interruption, cleaned)
        remark = self._remark_then_command(cleaned)
        if remark is not None:
            return remark
        first = small_talk_first(cleaned)
        if first is not None:
            chat, rest = first
            reply = self._act(rest)
            return replace(reply, text=f"{said_before(chat)} {reply.text}".strip())
        return self._act(cleaned)

    def _fragments_apart(self, text: str) -> Reply | None:
        """Return the reply to a line of sentences one of which is a fragment said of
        what came before ("bring me a beer. two actually", "Two, actually. And one to
        Alex.", "A coke. Oh and bring me an apple" to "What should I give Alex?"): each
        sentence is taken in turn, as if said one after another."""
        sentences = [s for s in _SENTENCE_END.split(text) if s.strip()]
        if len(sentences) < 2 and (self.pending is None or not _ANSWER_THEN_COMMAND.match(text)):
            return None
        lexicon = self.lexicon()
        sentences = [part for s in sentences for part in self._answer_and_command(s, lexicon)]
        if len(sentences) < 2:
            return None
        fragments = [read_fragment(s, lexicon, self.discourse) is not None
                     for s in sentences]
        said_of_before = bool(self.last_frames) or self.pending is not None
        if not any(fragments) or fragments[0] and not said_of_before:
            return None
        replies = [self._handle(s) for s in sentences]
        planned = [r for r in replies if r.kind is ReplyKind.PLAN]
        last = planned[-1] if planned else replies[-1]
        told = [r.text for r in replies if r.kind is ReplyKind.ACK and not r.frames
                and r.text not in _BARE_ACKS]  # "OK." says nothing beside the plan
        return replace(last, text=" ".join([*told, last.text]))

    def _answer_and_command(self, sentence: str, lexicon: Lexicon) -> list[str]:
        """Return a sentence cut where an answer ends and a command begins ("the red
        one, and also bring James an apple", to "Which book?"); else the sentence."""
        match = _ANSWER_THEN_COMMAND.match(sentence)
        if match is None or self.pending is None or verb_action(match["verb"].lower()) is None:
            return [sentence]
        if _SAID_OF_THE_ANSWER.search(match["command"]):
            return [sentence]  # "the nightstand is better, put it there": one act
        if read_fragment(match["answer"], lexicon, self.discourse) is None:
            return [sentence]
        # the command is more of the task, as "and ..." after the answer would say
        return [match["answer"], f"and {match['command']}"]

    def _remark_then_command(self, text: str) -> Reply | None:
        """Return the reply to "James looks hungry, give him an apple": the remark says
        who the command is about, so its person is the one "him" refers to."""
        parts = re.split(r"[,;.]", text, maxsplit=1)
        if len(parts) < 2 or not parts[1].strip():
            return None
        lexicon = self.lexicon()
        person = person_remarked_on(parts[0], lexicon)
        if person is None:
            return None
        self.discourse.remember_entity(person, "human", lexicon.gender_of(person))
        return self._act(parts[1].strip())

    def _answers_yes_or_no(self, text: str) -> bool:
        """Return True for "yes thanks" to an open question: an answer, not small talk."""
        words = answers.words_of(text)
        return self.pending is not None and bool(words) and (
            answers.gist(words[0]) in (Gist.YES, Gist.NO)
        )

    def _interrupted(self, interruption: Interruption, text: str) -> Reply:
        """Return the reply to "stop, bring me a beer instead" / "no wait, only two"."""
        if interruption.stops and self.pending is None and not self.last_frames:
            # "never mind, it doesn't matter" with no task: nothing to stop
            interruption = replace(interruption, stops=False)
        if interruption.stops:
            self._stop()
            if stays_put(interruption.rest):  # "forget everything, just stay here"
                interruption = replace(interruption, rest="")
        if not interruption.rest:
            if interruption.stops:
                return Reply("OK, I'll stop.", ReplyKind.CANCELLED)
            if answers.gist(text) is Gist.OTHER:
                return Reply("OK, I'm listening.", ReplyKind.ACK)
            return self._act(text)
        reply = self._act(interruption.rest, correcting=interruption.correcting)
        if not interruption.stops or reply.kind is ReplyKind.CANCELLED:
            return reply
        stopped = f"OK, I'll stop. {reply.text}"
        if reply.kind in (ReplyKind.PLAN, ReplyKind.QUESTION):
            return replace(reply, text=stopped)
        return Reply(stopped, ReplyKind.CANCELLED)

    def _dropped(self, text: str) -> Reply | None:
        """Return the reply to "forget the coke": the task without it (replanned), or
        the command said after it; None when the line drops nothing of the task."""
        dropping = dropping_of(text)
        task = self.pending.frames if self.pending is not None else self.last_frames
        if dropping is None or not task:
            return None
        snapshot = self.kb.snapshot()
        gone = frames_about(dropping.what, task, self.lexicon(), snapshot)
        if not gone:
            return self._given_to_another(dropping.what, dropping.rest, task)
        if self.pending is None and finished_part(task, self.finished):
            said = done_already(gone, spoken(snapshot))
            if not dropping.rest:
                return Reply(said, ReplyKind.ACK)
            reply = self._act(dropping.rest)
            return replace(reply, text=f"{said} {reply.text}")
        left = tuple(f for f in task if f not in gone)
        said = f"All right, I won't {describe_frames(gone, spoken(snapshot))}."
        self._stop()
        if dropping.rest:
            reply = self._act(dropping.rest)
            if reply.kind in (ReplyKind.PLAN, ReplyKind.QUESTION):
                return replace(reply, text=f"{said} {reply.text}")
        if not left:
            return Reply(said, ReplyKind.CANCELLED)
        reply = self.check_and_plan(left)
        return replace(reply, text=f"{said} {reply.text}")

    def _given_to_another(self, who: str, rest: str, task: tuple[Frame, ...]) -> Reply | None:
        """Return the reply to "forget Lisa, give it to James": the thing the task takes
        to the one dropped goes to the one said instead (asked of Lisa or not)."""
        name = who.strip().lower()
        served = [f for f in task if f.goal is not None and f.goal.lower() in (
            name, name.replace(" ", "_"))]
        if not served or not rest or not re.search(r"\b(?:it|them|that|those|one)\b", rest):
            return None
        self.pending, self.last_frames = None, task
        return self._act(f"{rest} instead")

    def _reordered(self, text: str) -> Reply | None:
        """Return the task replanned with one part first ("no, the pepsi first")."""
        what = first_of(text)
        if what is None or not self.last_frames or self.pending is not None:
            return None
        first = frames_about(what, self.last_frames, self.lexicon(), self.kb.snapshot())
        if not first or len(first) == len(self.last_frames):
            return None
        return self.check_and_plan(put_first(first, self.last_frames))

    def _stop(self) -> None:
        """Drop the task (kept for "carry on") and the question about it."""
        if self.last_frames:
            self.stopped = self.last_frames
        self.pending, self.last_frames, self.sought = None, (), ()
        self.stop_asked = True

    def _edit(
        self, text: str, lexicon: Lexicon, correcting: bool, *, only_places_held: bool = False
    ) -> Reply | None:
        """Return the replanned task after "Mary too", "actually three", "not James, Mary".

        ``only_places_held``: only a correction of a place the task already names.
        """
        fragment = read_fragment(text, lexicon, self.discourse, correcting=correcting)
        if fragment is None:
            return None
        snapshot = self.kb.snapshot()
        if only_places_held and not replaces_a_place(fragment, self.last_frames, snapshot):
            return None
        frames = edited(fragment, self.last_frames, snapshot)
        if frames is not None and says_then_first(text) and len(frames) > len(self.last_frames):
            # "and then to the bedroom": what the fragment adds comes after the task
            added = frames[len(self.last_frames)]
            frames = (*frames[: len(self.last_frames)], replace(added, then=True),
                      *frames[len(self.last_frames) + 1 :])
        if frames is None:
            return None
        remember_fragment(self.discourse, fragment, lexicon)
        if frames == self.last_frames and self.pending is None:
            # "yes, just one each" when each gets one already: the task as it stands
            what = describe_frames(frames, spoken(snapshot))
            return Reply(f"Right, I will {what}.", ReplyKind.ACK, frames=frames)
        return self.check_and_plan(frames)

    def _edit_then(self, text: str, lexicon: Lexicon) -> Reply | None:
        """Return the reply to a fragment and a command in one line ("the nightstand is
        better, put it there"): the fragment's names are what the command refers to."""
        parts = re.split(r"[,;.!?]", text, maxsplit=1)
        if len(parts) < 2 or not parts[1].strip():
            return None
        first, rest = parts
        if statement_of(first, lexicon, self.discourse) is not None:
            return None  # "the red one is Alex's, take it to him": a fact, then a command
        if only_going_on(first) or only_leading_first(first):
            return None  # "and after both, go to the kitchen": when, not what to change
        if extends_task(rest) or adds_to_task(rest):
            # "and the book I meant is the blue one, bring it too": the fragment names
            # what "it" is; the command adds it, and the task stays as it was
            named = read_fragment(first, lexicon, self.discourse)
            if named is not None and named.positive:
                remember_fragment(self.discourse, with_qualities_joined(named), lexicon)
                then = self._act(rest.strip())
                if then.kind is ReplyKind.PLAN:
                    return then
        edit = self._edit(first, lexicon, correcting=False)
        if edit is None:
            return None
        then = self._act(rest.strip())
        return then if then.kind is ReplyKind.PLAN else edit

    def _pronouns_named(self, text: str, snapshot: KnowledgeSnapshot) -> str:
        """Return a question with "she" / "he" as the person spoken of last of that
        gender ("is she in the bedroom?" after "bring Mary an orange")."""
        def named(match: re.Match[str]) -> str:
            gender = "female" if match.group(0).lower() == "she" else "male"
            for mention in reversed(self.discourse.mentions):
                entity = snapshot.entities.get(mention.name or "")
                if mention.top == "human" and mention.gender == gender and entity is not None:
                    return entity.name or match.group(0)
            return match.group(0)
        return _PERSON_PRONOUN.sub(named, text)

    def _remark(self, pieces: tuple[Piece, ...], lexicon: Lexicon) -> Reply:
        """Return the acknowledgement of a line that asks nothing ("Mary's gone to bed",
        "you're doing great", "is it raining"): its names are referents all the same."""
        for piece in telling(pieces):
            note_mentions(piece.text, lexicon, self.discourse)
        snapshot = self.kb.snapshot()
        answered = (knowledge_answer(self._pronouns_named(p.text, snapshot), snapshot, lexicon)
                    for p in pieces if p.shape is Shape.QUESTION)  # "how many apples do you have"
        said = next((a for a in answered if a is not None), None)
        asked = f" {self.pending.question.question}" if self.pending is not None else ""
        services = [p for p in pieces
                    if p.shape is Shape.QUESTION and _SERVICES & set(answers.words_of(p.text))]
        if said is None and services:
            # "could you tell me the weather?": a service the robot has not, refused as such
            return Reply(f"I can't tell you that, I'm afraid. {CAPABILITIES}{asked}",
                         ReplyKind.CANNOT)
        return Reply(f"{said or remark_reply(pieces)}{asked}", ReplyKind.ACK)
