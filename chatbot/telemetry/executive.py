"""Executive events logged to rerun: the plan, the current step, counters and a log.

Per task, on the ``sim`` and ``step`` timelines: the plan as a TextDocument (rewritten
on each replan), the step being executed as a TextDocument at ``plan/current``, three
Scalars (replans, steps done, places searched) that restart at 0 with each new task,
and every event as a line of TextLog.
"""

from __future__ import annotations

from typing import Any, Protocol

import rerun as rr

from chatbot.telemetry.paths import (
    CURRENT_STEP,
    EVENT_LOG,
    PLAN,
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
        self.step = 0
        self.replans = 0
        self.steps_done = 0
        self.searched: list[str] = []

    def __call__(self, event: _Event) -> None:
        data = event.to_json()
        kind = str(data.get("event", "event"))
        step = data.get("step")
        if isinstance(step, dict) and kind == "step_started":
            self.step = int(step.get("index", 0)) + 1
        stream = self.recorder.stream
        with self.recorder.lock:
            self.recorder.set_time(self.recorder.last_time, self.step)
            if kind in ("planned", "replanned") and isinstance(data.get("plan"), list):
                stream.log(PLAN, rr.TextDocument(_plan_text(data["plan"])))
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


def _plan_text(plan: list[dict[str, Any]]) -> str:
    return "\n".join(f"{s['index']}. {s['action']}({', '.join(s['args'])})" for s in plan)


def _ending(word: str, reason: str) -> str:
    """Return "done: <reason>", without saying "done:" twice when the reason does."""
    reason = reason.removeprefix(f"{word}:").strip()
    return f"{word}: {reason}" if reason else word


def _step_line(data: dict[str, Any]) -> str:
    """Return "moveTo(desk, study): go to the desk", with " (attempt 2)" on a retry."""
    step = data["step"]
    line = f"{step['action']}({', '.join(step['args'])})"
    if step.get("text"):
        line += f": {step['text']}"
    attempt = int(data.get("attempt", 1))
    return line + (f" (attempt {attempt})" if attempt > 1 else "")


def _sentence(kind: str, data: dict[str, Any]) -> str:
    step = data.get("step")
    what = f"{step['action']}({', '.join(step['args'])})" if isinstance(step, dict) else ""
    reason = data.get("reason", "")
    return " ".join(str(p) for p in (f"[{kind}]", what, reason) if p)


def executive_listener(mode: str) -> ExecutiveRecorder:
    """Return a listener recording to rerun for a ``--rerun`` mode (save:PATH or spawn).

    Raise RecorderError for a mode that is neither.
    """
    recorder = open_recorder(mode)
    if recorder is None:
        raise RecorderError("--rerun off records nothing: no listener to make")
    return ExecutiveRecorder(recorder)
