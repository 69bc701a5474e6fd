"""Executive events logged to rerun: the plan, the current step, counters and a log.

A new plan is a new task on the ``task`` timeline; a step started, one more on ``step``.
The plan is a TextDocument in the robot's words, steps numbered from 1 (rewritten on
each replan), beside the same plan as atoms at ``plan/atoms``; the step being executed
is a TextDocument at ``plan/current``; three Scalars (replans, steps done, places
searched) restart at 0 with each new task; every event is a line of TextLog.
"""

from __future__ import annotations

from typing import Any, Protocol

import rerun as rr

from chatbot.telemetry.paths import (
    CURRENT_STEP,
    EVENT_LOG,
    PLAN,
    PLAN_ATOMS,
    REPLANS,
    SEARCHED,
    STEPS_DONE,
)
from chatbot.telemetry.recorder import Recorder, RecorderError, open_recorder

WARNINGS = frozenset({"conflict", "step_failed", "goal_failed", "stopped"})
ENDINGS = {"goal_reached": "done", "goal_failed": "failed", "stopped": "stopped"}
"""Events that end a task, and the word the current-step panel shows for them."""


class _Event(Protocol):
    def to_json(self) -> dict[str, Any]: ...


class ExecutiveRecorder:
    """A listener for the executive that logs each event; ``recorder`` takes sim frames."""

    def __init__(self, recorder: Recorder) -> None:
        self.recorder = recorder
        self.replans = 0
        self.steps_done = 0
        self.searched: list[str] = []

    def __call__(self, event: _Event) -> None:
        data = event.to_json()
        kind = str(data.get("event", "event"))
        stream = self.recorder.stream
        with self.recorder.lock:
            if kind == "planned":
                self.recorder.clock.begin_task()
            elif kind == "step_started":
                self.recorder.clock.begin_step()
            self.recorder.clock.stamp(stream)
            if kind in ("planned", "replanned") and isinstance(data.get("plan"), list):
                stream.log(PLAN, rr.TextDocument(plan_words(data["plan"])))
                stream.log(PLAN_ATOMS, rr.TextDocument(plan_atoms(data["plan"])))
            self._log_progress(kind, data)
            level = rr.TextLogLevel.WARN if kind in WARNINGS else rr.TextLogLevel.INFO
            stream.log(EVENT_LOG, rr.TextLog(_sentence(kind, data), level=level))

    def _log_progress(self, kind: str, data: dict[str, Any]) -> None:
        """Update the current step and the counters for one event (under the lock)."""
        log = self.recorder.stream.log
        if kind == "planned":
            self.replans, self.steps_done, self.searched = 0, 0, []
            self._log_counters()
        elif kind == "replanned":
            self.replans += 1
            log(REPLANS, rr.Scalars(self.replans))
        elif kind == "step_done":
            self.steps_done += 1
            log(STEPS_DONE, rr.Scalars(self.steps_done))
        elif kind == "observed":
            fresh = [p for p in data.get("searched", ()) if p not in self.searched]
            if fresh:
                self.searched.extend(fresh)
                log(SEARCHED, rr.Scalars(len(self.searched)))
        if kind == "step_started":
            log(CURRENT_STEP, rr.TextDocument(_step_line(data)))
        elif kind in ENDINGS:
            log(CURRENT_STEP, rr.TextDocument(_ending(ENDINGS[kind], str(data.get("reason", "")))))

    def _log_counters(self) -> None:
        log = self.recorder.stream.log
        log(REPLANS, rr.Scalars(self.replans))
        log(STEPS_DONE, rr.Scalars(self.steps_done))
        log(SEARCHED, rr.Scalars(len(self.searched)))

    def close(self) -> None:
        self.recorder.close()


def plan_words(plan: list[dict[str, Any]]) -> str:
    """Return "1. go to the cupboard" per step: the robot's words, counted from 1."""
    return "\n".join(f"{int(s['index']) + 1}. {_words(s)}" for s in plan)


def plan_atoms(plan: list[dict[str, Any]]) -> str:
    """Return "1. moveTo(cupboard, kitchen)" per step: the planner's atoms."""
    return "\n".join(f"{int(s['index']) + 1}. {_atom(s)}" for s in plan)


def _atom(step: dict[str, Any]) -> str:
    return f"{step['action']}({', '.join(step['args'])})"


def _words(step: dict[str, Any]) -> str:
    """Return the step in words; the atom for a step the executive gave no words."""
    return str(step.get("text") or _atom(step))


def _ending(word: str, reason: str) -> str:
    """Return "done: <reason>", without saying "done:" twice when the reason does."""
    reason = reason.removeprefix(f"{word}:").strip()
    return f"{word}: {reason}" if reason else word


def _step_line(data: dict[str, Any]) -> str:
    """Return "step 1: go to the desk", with " (attempt 2)" on a retry."""
    step = data["step"]
    line = f"step {int(step.get('index', 0)) + 1}: {_words(step)}"
    attempt = int(data.get("attempt", 1))
    return line + (f" (attempt {attempt})" if attempt > 1 else "")


def _sentence(kind: str, data: dict[str, Any]) -> str:
    """Return one line of the event log: the kind, the step, and what the event adds."""
    step = data.get("step")
    what = _words(step) if isinstance(step, dict) else ""
    return " ".join(str(p) for p in (f"[{kind}]", what, *_details(kind, data)) if p)


def _details(kind: str, data: dict[str, Any]) -> list[str]:
    """Return what a line of the log says beyond its step ("[planned]" alone said nothing)."""
    if kind in ("planned", "replanned") and isinstance(data.get("plan"), list):
        count = len(data["plan"])
        steps = f"{count} step{'' if count == 1 else 's'}" if count else "nothing left to do"
        return [str(data.get("reason", "")), f"({steps})"]
    if kind == "assumed":
        return [f"{data.get('fact', '')} ({data.get('source', '')})"]
    if kind == "observed":
        said = [
            f"{name}: {', '.join(map(str, data[name]))}"
            for name in ("new", "gone", "searched")
            if data.get(name)
        ]
        return ["; ".join(said)]
    return [str(data.get("reason", ""))]


def executive_listener(mode: str) -> ExecutiveRecorder:
    """Return a listener recording to rerun for a ``--rerun`` mode (save:PATH or spawn).

    Raise RecorderError for a mode that is neither.
    """
    recorder = open_recorder(mode)
    if recorder is None:
        raise RecorderError("--rerun off records nothing: no listener to make")
    return ExecutiveRecorder(recorder)
