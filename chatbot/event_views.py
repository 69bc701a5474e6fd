"""The executive's events as the chat shows them: plan rows, statuses, robot lines.

A replan keeps the steps already done (or failed) at the top of the plan panel, marks
the steps it dropped as replaced, and appends the new plan below, so the user sees the
whole story of a task. Robot lines are short: what a person would want to hear.
"""

from __future__ import annotations

from collections.abc import Callable

from asp.run import events as ev
from asp.view import KnowledgeView
from chatbot.knowledge_words import known_in_words
from chatbot.session import (
    KnowledgeShown,
    PlanShown,
    RobotStatus,
    SessionEvent,
    StepState,
    StepStateChanged,
    StepView,
)
from kb.facts import Pred
from kb.snapshot import KnowledgeSnapshot
from kb.store import KnowledgeBase

KnowledgeListener = Callable[[KnowledgeSnapshot], None]
"""Told what the robot knows whenever the views show it (telemetry draws it)."""

MAX_KNOWLEDGE_LINES = 300


class EventViews:
    """Turns executive events into SessionEvents; one per session, fed in order."""

    def __init__(
        self,
        kb: KnowledgeBase,
        emit: Callable[[SessionEvent], None],
        on_knowledge: KnowledgeListener | None = None,
    ) -> None:
        self.kb = kb
        self.emit = emit
        self.on_knowledge = on_knowledge
        self.rows: list[StepView] = []
        self.offset = 0
        """Row of the current plan's first step."""
        self.current: str | None = None
        self._last_conflict = ""

    @property
    def steps_done(self) -> int:
        """Steps of this task that ended, done or failed, across its replans.

        The same count a transcript's ``after_steps`` means: a line said now replays
        once that many steps have ended.
        """
        return sum(1 for row in self.rows if row.status in (StepState.DONE, StepState.FAILED))

    def show(self, event: ev.ExecutiveEvent) -> str | None:
        """Update the views for one event; return a robot line to say, if any."""
        if isinstance(event, ev.Planned):
            self.current = None  # a new task: the last one's step is over
            self._new_plan(event.plan, keep_history=False)
            self._share_knowledge()
            return None
        if isinstance(event, ev.Replanned):
            self._new_plan(event.plan, keep_history=True)
            self._share_knowledge()
            if event.searching:
                return _sentence(event.reason)  # "The cup is not on the table; next I'll ..."
            if not event.reason or event.reason == self._last_conflict:
                return "So I made a new plan."
            return f"New plan: {event.reason}"
        if isinstance(event, ev.StepStarted):
            self.current = event.step.text or str(event.step)
            self._set(event.step, StepState.RUNNING)
            self.show_status()
            return None
        if isinstance(event, ev.StepDone):
            self._set(event.step, StepState.DONE)
            self.show_status()
            self._share_knowledge()
            return None
        if isinstance(event, ev.StepFailed):
            self._set(event.step, StepState.FAILED)
            self.show_status()
            self._share_knowledge()
            if not event.reason or event.status == "stopped":
                return None  # a stop is said once, as the task ends ("I stopped.")
            if _is_a_look(event.step):
                return None  # a search going on: the new plan says what and where next
            return f"That didn't work: {event.reason}"
        if isinstance(event, ev.Conflict) and event.reason and not (
            event.conflict is ev.ConflictKind.EFFECT and _is_a_look(event.step)
        ):
            self._last_conflict = event.reason
            return _sentence(event.reason)
        if isinstance(event, ev.Opportunity) and event.adopted:
            return f"I see {event.words or 'one'}: a better way to get what you want."
        if isinstance(event, ev.Observed) and (event.new or event.gone):
            self.show_knowledge()
        return None

    def _new_plan(self, plan: tuple[ev.StepRef, ...], *, keep_history: bool) -> None:
        kept: list[StepView] = []
        if keep_history:
            for row in self.rows:
                replaced = row.status in (StepState.PENDING, StepState.RUNNING)
                kept.append(
                    StepView(len(kept), row.text, StepState.REPLACED if replaced else row.status)
                )
        self.offset = len(kept)
        new = [StepView(self.offset + i, s.text or str(s)) for i, s in enumerate(plan)]
        self.rows = kept + new
        self.emit(PlanShown(tuple(self.rows)))

    def _set(self, step: ev.StepRef, status: StepState) -> None:
        row = self.offset + step.index
        if 0 <= row < len(self.rows):
            old = self.rows[row]
            self.rows[row] = StepView(old.index, old.text, status)
            self.emit(StepStateChanged(row, status))

    def show_status(self) -> None:
        """Emit where the robot is and what it holds, as the KB believes."""
        snapshot = self.kb.snapshot()
        near = room = None
        holding: list[str] = []
        for fact in snapshot.believed_facts():
            if fact.args[:1] != ("robot",) and fact.pred is not Pred.IN_HAND:
                continue
            if fact.pred is Pred.IS_NEAR:
                near = str(fact.args[1])
            elif fact.pred is Pred.IN_ROOM:
                room = str(fact.args[1])
            elif fact.pred is Pred.IN_HAND:
                holding.append(str(fact.args[0]))
        # in the robot's words: "near Jamie (the study)"; just through a door, near
        # nothing yet: "in the kitchen"
        view = KnowledgeView(snapshot)
        near_words = f"near {view.label(near)}" if near else None
        room_words = None
        if room:
            room_words = f"({view.label(room)})" if near else f"in {view.label(room)}"
        place = " ".join(p for p in (near_words, room_words) if p)
        held = tuple(sorted(view.label(thing) for thing in holding))
        self.emit(RobotStatus(place or "somewhere", held, self.current))

    def show_knowledge(self) -> None:
        """Emit what the robot believes and what it only assumes."""
        snapshot = self.kb.snapshot()
        if self.on_knowledge is not None:
            self.on_knowledge(snapshot)
        beliefs, assumptions = known_in_words(snapshot)
        self.emit(
            KnowledgeShown(
                tuple(beliefs[:MAX_KNOWLEDGE_LINES]), tuple(assumptions[:MAX_KNOWLEDGE_LINES])
            )
        )

    def _share_knowledge(self) -> None:
        """Tell the knowledge listener, if any, what the robot knows after a plan or step."""
        if self.on_knowledge is not None:
            self.on_knowledge(self.kb.snapshot())


def _is_a_look(step: ev.StepRef) -> bool:
    """Return True for a step that looks for a thing or a person."""
    return step.action in ("findObj", "findPerson")


def _sentence(text: str) -> str:
    """Return the text with a capital first letter and a full stop."""
    text = text[:1].upper() + text[1:]
    return text if not text or text[-1] in ".!?" else f"{text}."


