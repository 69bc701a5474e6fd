"""Executive events (plan, steps, conflicts, replans) logged to rerun as text."""

from __future__ import annotations

from typing import Any, Protocol

import rerun as rr

from chatbot.telemetry.recorder import PLAN, Recorder, RecorderError, open_recorder

EVENT_LOG = "plan/events"


class _Event(Protocol):
    def to_json(self) -> dict[str, Any]: ...


class ExecutiveRecorder:
    """A listener for the executive that logs each event; ``recorder`` takes sim frames."""

    def __init__(self, recorder: Recorder) -> None:
        self.recorder = recorder
        self.step = 0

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
                lines = [
                    f"{s['index']}. {s['action']}({', '.join(s['args'])})" for s in data["plan"]
                ]
                stream.log(PLAN, rr.TextDocument("\n".join(lines)))
            level = (
                rr.TextLogLevel.WARN
                if kind in ("conflict", "step_failed", "goal_failed")
                else rr.TextLogLevel.INFO
            )
            stream.log(EVENT_LOG, rr.TextLog(_sentence(kind, data), level=level))

    def close(self) -> None:
        self.recorder.close()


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
