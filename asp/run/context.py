"""What every part of the executive's loop works with, and how a task ends early.

The loop (asp/run/executive.py) plans (planning.py), executes a step (stepping.py,
acting.py), monitors the rest of the plan (monitoring.py) and replans; each part is
functions over one ``Crew`` (the robot, the KB, the planners, the limits, the stop
signal, the listeners) and the ``Task`` in progress.
"""

from __future__ import annotations

import logging
import threading
from collections.abc import Callable
from dataclasses import dataclass, field

from asp.planner import Planner
from asp.run import events as ev
from asp.run.briefing import Now, now_of
from asp.run.foresight import Foresight
from asp.run.homecoming import ending
from asp.run.report import Labels
from asp.run.task import Limits, Task
from kb.robot import Robot
from kb.store import KnowledgeBase

log = logging.getLogger(__name__)

STOPPED_BY_THE_USER = "stopped by the user"


class End(Exception):
    """Raised inside a task to end it with ``outcome``."""

    def __init__(self, outcome: ev.Outcome) -> None:
        super().__init__(outcome.reason)
        self.outcome = outcome


@dataclass
class Crew:
    """The executive's collaborators, shared by the parts of its loop."""

    kb: KnowledgeBase
    robot: Robot
    planner: Planner
    listeners: list[ev.Listener]
    limits: Limits
    clock: Callable[[], float]
    foresight: Foresight | None = None
    stop: threading.Event = field(default_factory=threading.Event)
    planning_s: list[float] = field(default_factory=list)
    """Time of every (re)planning call of the current task, for benchmarks."""
    _now: Now = field(default_factory=Now)
    _now_changed: threading.Condition = field(default_factory=threading.Condition)

    def emit(self, event: ev.ExecutiveEvent) -> None:
        for listener in self.listeners:
            try:
                listener(event)
            except Exception:  # a broken display must not stop the robot
                log.exception("an event listener failed on %s", event.kind)

    @property
    def now(self) -> Now:
        """Return what the task is doing, for ``explain`` from any thread."""
        with self._now_changed:
            return self._now

    def next_step_known(self, timeout_s: float) -> Now:
        """Return what the task is doing once it has a step to do (or no task runs), or
        as it is when ``timeout_s`` passes: a "why?" asked while the first plan is being
        made is answered with the step it brings, as a moment later."""
        with self._now_changed:
            self._now_changed.wait_for(
                lambda: self._now.step is not None or not self._now.working, timeout_s
            )
            return self._now

    def expect_task(self) -> None:
        """Mark a task handed over to ``run`` from another thread, before it begins."""
        with self._now_changed:
            self._now = Now(working=True)

    def update_now(self, task: Task | None) -> None:
        now = Now() if task is None else now_of(task, task.snapshot)
        with self._now_changed:
            self._now = now
            self._now_changed.notify_all()

    def stopped(self) -> ev.Outcome:
        """Return the ending of a task the person stopped, said once."""
        self.emit(ev.Stopped(STOPPED_BY_THE_USER))
        return ev.Outcome(ev.OutcomeStatus.STOPPED, STOPPED_BY_THE_USER)

    def failed(
        self, task: Task, status: ev.OutcomeStatus, reason: str, back: str | None
    ) -> ev.Outcome:
        """Return a failed ending, with where the robot looked and what it holds; ``back``
        says why it is not back with the speaker (None: it is)."""
        reason = ending(reason, task.snapshot, task.searched, back)
        self.emit(ev.GoalFailed(reason))
        return ev.Outcome(status, reason)


def labels(task: Task) -> Labels:
    """Return the names of things as the task's snapshot knows them (and one it has
    forgotten since, by what the task asks of it)."""
    return Labels(task.snapshot, task.constraints())
