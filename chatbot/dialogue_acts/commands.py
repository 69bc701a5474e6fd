"""Commands: a line understood as frames, checked against the KB, asked about or planned.

Only a reference that fits several known things is asked about ("Which table: ...?");
what the robot knows nowhere is searched for at the likeliest places, as the paper
does (Algorithm 1, Scenario 1), and the reply says where it looks first.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import replace

from asp.goals import Goal, GoalError
from asp.held_by_others import held_by_others
from asp.planner import Planner
from asp.request import problem_for
from asp.run.monitor import already_done, goal_holds, meeting
from asp.run.report import Labels, join, met_text
from asp.view import spoken
from chatbot.dialogue_acts.dropping import finished_part
from chatbot.dialogue_acts.ellipsis import with_nouns_restored, with_task_verb
from chatbot.dialogue_acts.insertion import Placement, inserted, placement_of, swapped_in
from chatbot.dialogue_acts.reassign import reassigned
from chatbot.dialogue_acts.turns import Pending, TurnActs
from chatbot.nlu.caveats import caveat_text
from chatbot.nlu.checks import (
    after_task,
    before_task,
    guessed_places,
    sentence,
    vague_referent,
)
from chatbot.nlu.coref import Role
from chatbot.nlu.describe import choice_labels, describe_frames, looking_text, or_and_list
from chatbot.nlu.gapping import with_both_named, with_recipient_after
from chatbot.nlu.mentions import Mention, MentionKind
from chatbot.nlu.new_kinds import new_kinds_text
from chatbot.nlu.reply import Reply, ReplyKind
from chatbot.nlu.rewrite import fill_slot, is_negated
from chatbot.nlu.spelling import correction_text
from chatbot.nlu.teach import welcome_newcomers
from chatbot.nlu.understand import Parser, Understander, Understanding
from chatbot.nlu.wording import Clarify, ClarifyKind, unread_text
from kb.facts import Fact, FactError, Pred
from kb.frames import SPEAKER, Action, Attr, Frame, FrameError
from kb.lexicon import Lexicon
from kb.snapshot import KnowledgeSnapshot


def met_already(goal: Goal, snapshot: KnowledgeSnapshot) -> str | None:
    """Return the goal in words when it holds before any step ("Mary already has the
    red book"), as the executive would find on its first look; None when it does not."""
    excluded = already_done(goal, snapshot)  # "a coke" asks for one more, not one held
    if not goal.conditions or not goal_holds(goal, snapshot, excluded):
        return None
    label = Labels(snapshot)
    return join([met_text(c, meeting(goal, c, snapshot, excluded), label, snapshot.speaker)
                 for c in goal.conditions])


class CommandActs(TurnActs):
    """A command's way from words to a plan, or to the question that stands before it."""

    parser: Parser
    planner: Planner
    confirm: bool
    """Ask "Shall I ...?" before planning."""
    caveat: str
    """What the command asked that the robot cannot judge, said with its plan."""

    def _command(self, text: str, lexicon: Lexicon) -> Reply:
        given = reassigned(text, self.last_frames, lexicon, self.discourse)
        if given is not None:  # "the apple goes to Alex"
            return self.check_and_plan(given)
        text = with_recipient_after(text, self._someone_else)  # "bring her Mary's book"
        text = with_both_named(text, self._last_two_people())  # "bring them both a beer"
        said = placement_of(text, bool(self.last_frames))
        kinds = self.kb.snapshot().kinds()
        text = with_nouns_restored(said.text, self.discourse, lexicon, kinds)
        understander = Understander(self.parser, lexicon)
        understanding = understander.understand(text, self.discourse)
        placed = self._placed(understanding, said)
        if placed is not None:
            return self._understood(replace(understanding, frames=placed))
        said_in_full = with_task_verb(text, self.last_frames, lexicon) if said.extends else None
        if understanding.error is not None and said_in_full is not None:
            # "and my own cup too": the task's verb left out, with words no fragment reads
            understanding = understander.understand(said_in_full, self.discourse)
        done = finished_part(self.last_frames, self.finished)  # nothing of it is left to do
        carried_on = None if said.extends or done else self._carried_on(text, understanding)
        if carried_on is not None:
            # "go to the dining room" / "look for a bowl" / "bring it back to me": what is
            # done with the thing the task gets or looks for takes that part's place
            understanding = replace(understanding, frames=carried_on)
        elif said.extends and self.last_frames and understanding.error is None and not done:
            understanding = replace(understanding, frames=to_the_same_person(
                understanding.frames, self.last_frames, said.text))
            understanding = after_task(understanding, self.last_frames, ordered=said.ordered)
        reply = self._understood(understanding)
        # what no frame used is named back with whatever the robot does about the rest
        note = unread_text(understanding.unread)
        if not note:
            return reply
        return replace(reply, text=f"{note} {reply.text}", unread=understanding.unread)

    def _counts_as_planned(self, frames: tuple[Frame, ...]) -> None:
        """Give the things the task counts their count in the task ("two cups" then
        "make it three": "them" is three cups now)."""
        mentions = self.discourse.mentions
        for frame in frames:
            count = next((m.value for m in frame.modifiers_of(frame.object or "")
                          if m.attr is Attr.NUMBER and isinstance(m.value, int)), None)
            if count is None:
                continue
            for index in range(len(mentions) - 1, -1, -1):
                if mentions[index].name == frame.object:
                    if mentions[index].number not in (None, count):
                        mentions[index] = replace(mentions[index], number=count)
                    break

    def _carried_on(self, text: str, understanding: Understanding) -> tuple[Frame, ...] | None:
        """Return the task with a delivery or a placing of "it" in the place of the part
        that gets or looks for that thing and does nothing with it yet, or with where to
        get "it" from said ("get it from the fridge"); None if the line is neither."""
        if understanding.error is not None or len(understanding.frames) != 1:
            return None
        frame = understanding.frames[0]
        if frame.object is None or not _SAID_AS_IT.search(text):
            return None
        kinds = self.kb.snapshot().kinds()
        kind = kinds.get(frame.object, frame.object)
        task = self.last_frames

        def part_of_it(acts: tuple[Action, ...] | None) -> int | None:
            return next((i for i, part in enumerate(task) if part.object is not None
                         and (acts is None or part.action in acts)
                         and kinds.get(part.object, part.object) == kind), None)

        if frame.action in (Action.GET, Action.FIND) and frame.source is not None:
            # "bring me a coke" / "get it from the fridge": where to get the task's thing
            index = part_of_it(None)
            if index is None:
                return None
            frame = replace(task[index], source=frame.source)
        elif frame.action in (Action.BRING, Action.GIVE, Action.PUT):
            index = part_of_it((Action.GET, Action.FIND))
            if index is None:
                return None
        else:
            return None
        return (*task[:index], frame, *task[index + 1:])

    def _last_two_people(self) -> tuple[str, str] | None:
        """Return the names of the two people spoken of last, None if fewer were."""
        snapshot = self.kb.snapshot()
        names: list[str] = []
        for mention in reversed(self.discourse.mentions):
            entity = snapshot.entities.get(mention.name or "")
            if mention.top == "human" and entity is not None and entity.name and (
                entity.name not in names
            ):
                names.append(entity.name)
            if len(names) == 2:
                return names[1], names[0]
        return None

    def _to_the_recipients_room(self, new: Sequence[Frame]) -> bool:
        """Return True for a command taking the task's thing to the room the person the
        task brings it to is in: the same delivery, said by the room."""
        if len(new) != 1 or new[0].object is None:
            return False
        snapshot = self.kb.snapshot()
        # "take it there" is read with "there" as where to get it from, too
        room = new[0].goal or new[0].source
        if room is None or not snapshot.is_a(room, "room"):
            return False
        facts = snapshot.believed_facts() | snapshot.assumed_facts()
        return any(
            f.object == new[0].object and f.goal is not None
            and snapshot.types.top(snapshot.entities[f.goal].type) == "human"
            and Fact(Pred.IN_ROOM, (f.goal, room)) in facts
            for f in self.last_frames if f.goal in snapshot.entities
        )

    def _someone_else(self, pronoun: str, owner: str) -> str | None:
        """Return the name of the person last spoken of whom ``pronoun`` fits, other than
        ``owner``; None when no one else fits."""
        snapshot = self.kb.snapshot()
        found = self.discourse.resolve_other(
            Mention(MentionKind.PRONOUN, pronoun.lower(), 0, 0), Role.PERSON, owner
        )
        entity = snapshot.entities.get(found.name or "") if found is not None else None
        return entity.name or None if entity is not None else None

    def _placed(self, understanding: Understanding, said: Placement) -> tuple[Frame, ...] | None:
        """Return the task with the command's frames where the person put them: before
        a step, before the task ("but first"), or in place of the part they replace
        ("give it to James instead"); None when the command is no such part."""
        if understanding.error is not None or not self.last_frames:
            return None
        if said.first and finished_part(self.last_frames, self.finished):
            return None  # "but first ..." after the task is done: a task of its own
        new = [f for f in understanding.frames if f not in self.last_frames]
        if self._to_the_recipients_room(new):
            return self.last_frames  # "he's in the bedroom, take it there": to him, as it was
        if said.step is not None:
            return inserted(self.last_frames, new, said.step)
        if said.first:
            return before_task(understanding, self.last_frames).frames
        return swapped_in(self.last_frames, new) if said.instead else None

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
        # "and don't come to me after, go to Alex": the part said not to do is dropped
        unsaid = {(f.action, f.object, f.goal) for f in negated}
        frames = tuple(f for f in frames
                       if not is_negated(f) and (f.action, f.object, f.goal) not in unsaid)
        frames = welcome_newcomers(
            self.kb, frames, understanding.strangers, understanding.new_kinds
        )
        if understanding.clarify is not None:
            sought = self._sought_again(frames, understanding.clarify)
            if sought is not None:  # "can you look in the living room" for the phone
                return self.check_and_plan(sought)
            return self._ask(frames, understanding.clarify)
        return self.check_and_plan(frames)

    def _sought_again(
        self, frames: tuple[Frame, ...], question: Clarify
    ) -> tuple[Frame, ...] | None:
        """Return the frames with a search that names nothing to find given the one
        thing the task is about; None when the question is no such one."""
        index = question.frame
        if question.kind is not ClarifyKind.WHAT or question.slot != "object" or index is None:
            return None
        if index >= len(frames) or frames[index].action is not Action.FIND:
            return None
        things = {f.object: f for f in self.last_frames if f.object is not None
                  and f.action is not Action.MOVE}
        if len(things) != 1:
            return None
        (thing, said), = things.items()
        found = replace(frames[index], object=thing,
                        modifiers=(*frames[index].modifiers, *said.modifiers_of(thing)))
        return (*frames[:index], found, *frames[index + 1 :])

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
        self._counts_as_planned(frames)
        try:
            problem = problem_for(frames, snapshot)
            held = held_by_others(problem.goal, snapshot, frames)  # who has what (issue 14)
            if held.refusal:
                kind = ReplyKind.ACK if held.answers_only else ReplyKind.CANNOT
                return Reply(held.refusal, kind, frames=frames)
            done = met_already(problem.goal, snapshot)
            if done is not None:  # "bring Mary the red book" when she has it
                return Reply(f"{done[:1].upper()}{done[1:]}: there is nothing to do.",
                             ReplyKind.ACK, frames=frames)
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
        if len(set(labels)) == 1 and snapshot.types.top(snapshot.kinds().get(
            options[0], name)) == "object":
            # "the key or the key": nothing tells them apart, so any of them will do
            return self.check_and_plan(fill_slot(frames, index, slot, options[0]))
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
                # a kind, or a piece named as its kind is and said as the kind ("the bed")
                as_kind = name not in snapshot.entities or any(
                    m.of == name and m.attr is Attr.DETERMINER for m in frame.modifiers)
                if name in snapshot.types and as_kind:
                    options = tuple(c for c in error.candidates if snapshot.is_a(c, name))
                    if options:
                        return self._ask_which(frames, index, slot, name, options, snapshot)
        return Reply(sentence(str(error)), ReplyKind.CANNOT, frames=frames)


_TOO = re.compile(r"\b(?:too|as\s+well|also)\s*[.!]*$", re.IGNORECASE)
_WHOM_SAID = re.compile(r"\b(?:me|us|to|for|here|him|her|them)\b", re.IGNORECASE)


def to_the_same_person(
    frames: Sequence[Frame], task: Sequence[Frame], text: str
) -> tuple[Frame, ...]:
    """Return the frames of "take that too" said after "take it to him": what is taken
    as well goes where the task takes its things, to the one person it serves. Frames
    of a line that says whom (or no "too"), or of a task for several people, stay."""
    people = {f.goal for f in task if f.action in (Action.BRING, Action.GIVE) and f.goal}
    if len(people) != 1 or not _TOO.search(text) or _WHOM_SAID.search(_TOO.sub("", text)):
        return tuple(frames)
    (person,) = people
    return tuple(
        replace(f, action=Action.BRING, goal=person)
        if f.action in (Action.GET, Action.BRING) and f.goal in (None, SPEAKER) and f not in task
        else f
        for f in frames
    )
_SAID_AS_IT = re.compile(r"\b(?:it|them|that\s+one|this\s+one)\b", re.IGNORECASE)
"""The task's thing said again as a pronoun ("bring it back to me")."""
