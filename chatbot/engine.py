"""One conversation with one robot: dialogue, executive, simulated robot, telemetry.

The chat backend and the transcript replay both drive a RobotSession: ``handle(text)``
answers a user line (questions, knowledge, a new task) from the caller's thread, while
a task runs in a thread of its own so that "stop", "why?" and new knowledge are heard
between its steps. Everything the session has to say goes out as SessionEvents.
"""

from __future__ import annotations

import re
import threading
from collections.abc import Callable
from dataclasses import dataclass, field, replace

from asp.goals import Goal
from asp.planner import Planner
from asp.run.events import (
    Conflict,
    ExecutiveEvent,
    Outcome,
    OutcomeStatus,
    StepDone,
    StepFailed,
    StepStarted,
)
from asp.run.executive import Executive
from asp.run.task import Limits
from asp.view import spoken
from chatbot.dialogue import Dialogue, Reply, ReplyKind
from chatbot.event_views import EventViews, KnowledgeListener
from chatbot.nlu.describe import choice_labels, describe_frames
from chatbot.nlu.understand import Parser
from chatbot.session import BackendError, Busy, RobotSaid, SessionEvent, TaskEnded
from kb.frames import Frame
from kb.robot import Robot
from kb.store import KnowledgeBase

Emit = Callable[[SessionEvent], None]
WHY = re.compile(
    r"^\s*(why|why\s+(that|this|so)|what\s+are\s+you\s+doing|what\s+is\s+the\s+plan|"
    r"what('s| is) going on)\s*[?.!]*\s*$",
    re.IGNORECASE,
)
GAVE_UP = frozenset({OutcomeStatus.FAILED, OutcomeStatus.TIMEOUT})
"""How a task ends when the robot gave up on it and told the person why."""


@dataclass
class TurnRecord:
    """One user line, the robot's immediate answer, and when it was said."""

    user: str
    reply: str = ""
    after_steps: int | None = None
    """Steps of the running task done when the line came (None: the robot was idle)."""


@dataclass
class TaskRecord:
    """What one task did, for transcripts and expectations."""

    frames: tuple[Frame, ...]
    goal: Goal | None = None
    """The goal the dialogue planned for these frames, run as it is (built once)."""
    actions: list[tuple[str, tuple[str, ...]]] = field(default_factory=list)
    conflicts: list[Conflict] = field(default_factory=list)
    outcome: Outcome | None = None
    superseded: bool = False
    """Stopped to be replanned with a hint: its stop is no news to the person."""


class RobotSession:
    """A dialogue with a robot; ``handle`` is called from one thread at a time."""

    def __init__(
        self,
        kb: KnowledgeBase,
        parser: Parser,
        robot: Robot,
        emit: Emit,
        *,
        listeners: tuple[Callable[[ExecutiveEvent], None], ...] = (),
        limits: Limits | None = None,
        knowledge_listener: KnowledgeListener | None = None,
    ) -> None:
        self.kb = kb
        self.robot = robot
        self._emit = emit
        self.dialogue = Dialogue(kb, parser, Planner())
        self.views = EventViews(kb, emit, knowledge_listener)
        self.executive = Executive(
            kb,
            robot,
            Planner(),
            listeners=(self._on_event, *listeners),
            limits=limits,
            foresight=Planner(),  # a search's next plan is made while the robot looks
        )
        self.tasks: list[TaskRecord] = []
        self.turns: list[TurnRecord] = []
        self.said: list[str] = []
        self._lock = threading.Condition()
        self._task_thread: threading.Thread | None = None
        self._steps_done = 0
        self._given_up: tuple[Frame, ...] = ()
        """What the robot said last it could not do: refused, or a task it gave up on."""

    # -- from the driver thread ----------------------------------------------------------

    def handle(self, text: str) -> None:
        """Answer one user line: a question, knowledge, a new task, stop or why."""
        turn = TurnRecord(text, after_steps=self._steps_done if self.busy else None)
        self.turns.append(turn)
        if WHY.match(text):
            turn.reply = self.executive.explain() if self.busy else self._idle_explanation()
            self.say(turn.reply)
            return
        reply = self.dialogue.handle(text)
        # "stop, bring me a beer instead" stops the task whatever the rest of the line is
        stopping = reply.kind is ReplyKind.CANCELLED or self.dialogue.stop_asked
        if stopping and self.busy:
            self.executive.request_stop()
        reply = self._after_a_failure(reply)
        if reply.kind is ReplyKind.PLAN and self.busy:
            reply = self._planned_once_stopped(reply)
        if reply.kind is ReplyKind.CANNOT and reply.frames:
            self._given_up = reply.frames  # "Mary has the only coke I know of, ..."
        frames = self._still_to_do(reply.frames) if reply.kind is ReplyKind.PLAN else ()
        turn.reply = self._dropped_task_said(reply, self._only_what_is_left(reply, frames))
        self.say(turn.reply, self._choices(reply))
        if reply.kind is ReplyKind.PLAN:
            self._start_task(frames, goal=reply.goal if frames == reply.frames else None)
        elif reply.kind is ReplyKind.ACK and reply.frames and self._steerable(reply.frames):
            # a hint where to look ("it's in the cupboard"): the task is replanned with it
            # from where the robot is, and keeps what it holds
            self._start_task(reply.frames, superseding=True)

    def say(self, text: str, choices: tuple[str, ...] = ()) -> None:
        """Send a robot line to the listener and keep it for the transcript."""
        if not text:
            return
        self._keep(text)
        self._emit(RobotSaid(text, choices))

    def _keep(self, text: str) -> None:
        """Keep a robot line for the transcript (any thread)."""
        with self._lock:
            self.said.append(text)

    @property
    def busy(self) -> bool:
        thread = self._task_thread
        return thread is not None and thread.is_alive()

    def stop(self) -> None:
        """Stop the running task at the next step boundary (thread-safe)."""
        if self.busy:
            self.executive.request_stop()

    def wait_idle(self, timeout_s: float) -> bool:
        """Wait until no task runs; return False if one still runs after the timeout."""
        thread = self._task_thread
        if thread is not None:
            thread.join(timeout_s)
        return not self.busy

    def wait_steps(self, count: int, timeout_s: float) -> bool:
        """Wait until the running task finished ``count`` steps (or ended)."""
        with self._lock:
            return self._lock.wait_for(
                lambda: self._steps_done >= count or not self.busy, timeout=timeout_s
            )

    def close(self, timeout_s: float = 10.0) -> None:
        """Stop the task, wait for it, and release the robot."""
        self.stop()
        self.wait_idle(timeout_s)
        self.robot.close()

    # -- the task thread -----------------------------------------------------------------

    def _still_to_do(self, frames: tuple[Frame, ...]) -> tuple[Frame, ...]:
        """Return the frames left to do: "and then go to the bedroom" said after the task
        before it was done extends a task that needs no doing again."""
        last = self.tasks[-1] if self.tasks and not self.busy else None
        reached = last is not None and last.outcome is not None and last.outcome.ok
        if last is None or not reached:
            return frames
        done = len(last.frames)
        return frames[done:] if frames[:done] == last.frames and frames[done:] else frames

    def _after_a_failure(self, reply: Reply) -> Reply:
        """Return the reply planned again without what the robot said it could not do
        when the command only extends that (``added_after_giving_up``)."""
        if not reply.frames or self.busy:
            return reply
        rest = added_after_giving_up(self._given_up, reply.frames)
        return self.dialogue.check_and_plan(rest) if rest else reply

    def _planned_once_stopped(self, reply: Reply) -> Reply:
        """Return the reply to a command that replaces (or extends) the running task,
        planned again once that task has stopped: planned while it ran, the first place
        to look was chosen from where the robot was then and without the places the old
        task had looked at, so the new task would not do what the reply said. The old
        task's "I stopped." now comes before the reply, not after it, where it read as
        the end of the new task."""
        leaving = self._dropped_task_said(reply, "").strip()  # said while it still runs
        self.executive.request_stop()
        if not self.wait_idle(60.0):
            return reply
        fresh = self.dialogue.check_and_plan(reply.frames)
        # what came before the plan ("OK, I'll stop.") is still what the person was told
        start = reply.text.find("OK, I will ") if fresh.kind is ReplyKind.PLAN else -1
        head = reply.text[:start] if start > 0 else ""
        return replace(fresh, text=" ".join(filter(None, (leaving, head.strip(), fresh.text))))

    def _only_what_is_left(self, reply: Reply, frames: tuple[Frame, ...]) -> str:
        """Return the reply, saying only what is left to do when a done task was extended."""
        if not frames or frames == reply.frames:
            return reply.text
        entities = spoken(self.kb.snapshot())
        said = f"OK, I will {describe_frames(reply.frames, entities)}."
        left = f"OK, I will {describe_frames(frames, entities)}."
        return reply.text.replace(said, left, 1)

    def _dropped_task_said(self, reply: Reply, text: str) -> str:
        """Return the reply, saying which running task a new one replaces: a new command
        mid-task drops the old one (between two steps), and the person should know."""
        if reply.kind is not ReplyKind.PLAN or not self.busy or not self.tasks:
            return text
        running = self.tasks[-1].frames
        if self.dialogue.stop_asked or reply.frames[: len(running)] == running:
            return text  # "stop, ..." said it; "and then ..." keeps the running task
        old = describe_frames(running, spoken(self.kb.snapshot()))
        return f"I'll leave what I was doing ({old}) for this. {text}"

    def _steerable(self, frames: tuple[Frame, ...]) -> bool:
        """Return True if a hint about ``frames`` should (re)start their task: it runs,
        or it ended without reaching its goal (the hint is where to try again)."""
        last = self.tasks[-1] if self.tasks else None
        if last is None or last.frames != frames:
            return False
        return self.busy or (
            last.outcome is not None and last.outcome.status is not OutcomeStatus.REACHED
        )

    def _start_task(
        self, frames: tuple[Frame, ...], *, superseding: bool = False, goal: Goal | None = None
    ) -> None:
        if self.busy:  # a change of task: the old one stops between two steps
            if superseding:
                self.tasks[-1].superseded = True
            self.executive.request_stop()
            self.wait_idle(60.0)
        record = TaskRecord(frames, goal)
        self._given_up = ()
        self.tasks.append(record)
        self.dialogue.finished = ()  # a task runs: dropping a part of it changes it
        with self._lock:
            self._steps_done = 0
        self.executive.expect_task()
        self._task_thread = threading.Thread(
            target=self._run_task, args=(record,), name="semplan-task", daemon=True
        )
        self._task_thread.start()

    def _run_task(self, record: TaskRecord) -> None:
        self._emit(Busy(True, "working on the task"))
        try:
            outcome = self.executive.run(record.goal if record.goal is not None else record.frames)
        except Exception as error:  # shown to the user; the session goes on
            self._emit(BackendError(f"the task failed inside the robot: {error}"))
            outcome = Outcome(OutcomeStatus.FAILED, f"something went wrong inside me ({error})")
        record.outcome = outcome
        if outcome.status in GAVE_UP:
            self._given_up = record.frames  # the person hears why, and may settle for less
        if outcome.status is OutcomeStatus.REACHED:
            self.dialogue.finished = record.frames  # "skip the apple" now changes nothing
        if not (record.superseded and outcome.status is OutcomeStatus.STOPPED):
            line = _outcome_line(outcome)
            self._keep(line)
            # one line: the chat shows it in the colour of the outcome
            self._emit(TaskEnded(outcome.ok, line))
        self.views.show_knowledge()
        self._emit(Busy(False, ""))
        with self._lock:
            self._lock.notify_all()

    def _on_event(self, event: ExecutiveEvent) -> None:
        if isinstance(event, StepStarted) and self.tasks:
            self.tasks[-1].actions.append((event.step.action, event.step.args))
        if isinstance(event, Conflict) and self.tasks:
            self.tasks[-1].conflicts.append(event)
        line = self.views.show(event)
        superseded = bool(self.tasks) and self.tasks[-1].superseded
        if line and not superseded:  # a step cut short to replan with a hint is no news
            self.say(line)
        if isinstance(event, StepDone | StepFailed):
            with self._lock:
                self._steps_done += 1
                self._lock.notify_all()

    def _choices(self, reply: Reply) -> tuple[str, ...]:
        """Return the choices of a question as words the dialogue understands back."""
        if reply.kind is not ReplyKind.QUESTION or not reply.choices:
            return ()
        return tuple(choice_labels(reply.choices, spoken(self.kb.snapshot())))

    def _idle_explanation(self) -> str:
        last = next((t.outcome for t in reversed(self.tasks) if t.outcome is not None), None)
        if last is None:
            return "I'm not doing anything right now. Tell me what to do."
        return f"I'm not doing anything right now. Last time: {last.reason}"


def added_after_giving_up(
    given_up: tuple[Frame, ...], frames: tuple[Frame, ...]
) -> tuple[Frame, ...]:
    """Return what ``frames`` add to ``given_up``, what the robot said last it could not
    do (a task it gave up on, or a command it refused), else ().

    "ok, then bring me a coke" said after the robot told why it could not bring a pepsi
    is the coke alone: the person heard the failure and settles for the rest, and the
    robot would only fail the same way again. A stopped task is not given up ("carry
    on" resumes it), and what is asked again whole is tried again.
    """
    done = len(given_up)
    return frames[done:] if given_up and frames[:done] == given_up else ()


def _outcome_line(outcome: Outcome) -> str:
    if outcome.status is OutcomeStatus.REACHED:
        reason = outcome.reason.removeprefix("done:").strip()
        return f"Done: {reason}." if reason else "Done."
    if outcome.status is OutcomeStatus.STOPPED:
        # "stopped by the user" is the person's own stop: no need to tell them why
        why = "" if "by the user" in outcome.reason else f" ({outcome.reason})"
        return f"I stopped{why}."
    # the reason is also said inside sentences ("Last time: there was no coke ..."):
    # only the line of its own starts with a capital
    return outcome.reason[:1].upper() + outcome.reason[1:]
