"""A scripted ChatBackend for the TUI tests: a few known commands, played from a thread.

It keeps the contract the real backend keeps (every method but shutdown returns at
once; events come from its own worker thread) and records what the app asked of it.
Known lines:
- "bring me a cup": asks which cup; the answer starts a four-step plan.
- "go to the kitchen": a one-step plan.
- "patrol": three steps that each wait for ``release_step`` (or a stop).
- "explode": the worker raises; the worker turns that into a BackendError.
Anything else gets "Sorry, I don't know how to ...".
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from chatbot.session import (
    Busy,
    Emit,
    KnowledgeShown,
    PlanShown,
    RobotSaid,
    RobotStatus,
    SessionEvent,
    SessionWorker,
    StepState,
    StepStateChanged,
    StepView,
    TaskEnded,
)

CUP_QUESTION = "Which cup, the white cup or the red cup?"
CUP_CHOICES = ("the white cup", "the red cup")
BELIEFS = ("cup1 is on the kitchen table", "the robot is in the study")
ASSUMPTIONS = ("a coke is in the fridge",)
STEP_WAIT_S = 10.0


@dataclass
class Calls:
    """What the app asked the backend to do, in order."""

    submitted: list[str] = field(default_factory=list)
    stops: int = 0
    explains: int = 0
    saved: list[Path] = field(default_factory=list)
    resets: int = 0
    worlds: list[Path] = field(default_factory=list)
    shutdowns: list[float] = field(default_factory=list)


class ScriptedBackend:
    """See the module docstring; ``release_step`` lets a "patrol" step finish."""

    def __init__(self, *, loading: str = "loading language models", hold: bool = False) -> None:
        self.calls = Calls()
        self.loading = loading
        self.finish_loading = threading.Event()
        """Loading waits for this when ``hold`` is set, as slow models would."""
        if not hold:
            self.finish_loading.set()
        self.release_step = threading.Semaphore(0)
        self.started = threading.Event()
        self._stop = threading.Event()
        self._pending_question = False
        self._worker: SessionWorker | None = None
        self._emit_to_app: Emit | None = None
        self.transcript: list[dict[str, str]] = []
        self.closed_cleanly: bool | None = None

    # -- ChatBackend -------------------------------------------------------------------

    def start(self, emit: Emit) -> None:
        self._emit_to_app = emit
        self._worker = SessionWorker(emit)
        self._worker.start()
        self._worker.post(self._load)

    def submit(self, text: str) -> None:
        self.calls.submitted.append(text)
        self._stop.clear()
        self._post(lambda: self._handle(text))

    def stop_task(self) -> None:
        self.calls.stops += 1
        self._stop.set()

    def explain(self) -> None:
        self.calls.explains += 1
        self._post(lambda: self._say("I am doing what you asked."))

    def save_transcript(self, path: Path) -> None:
        self.calls.saved.append(path)
        self._post(lambda: self._write_transcript(path))

    def reset(self) -> None:
        self.calls.resets += 1
        self._stop.set()
        self._post(self._load)

    def load_world(self, path: Path) -> None:
        self.calls.worlds.append(path)
        self._stop.set()
        self._post(self._load)

    def shutdown(self, timeout_s: float) -> None:
        self.calls.shutdowns.append(timeout_s)
        self._stop.set()
        if self._worker is not None:
            self.closed_cleanly = self._worker.close(timeout_s)

    # -- the script --------------------------------------------------------------------

    def _post(self, job: Callable[[], None]) -> None:
        assert self._worker is not None, "the app must start the backend first"
        self._worker.post(job)

    def _emit(self, event: SessionEvent) -> None:
        assert self._emit_to_app is not None
        self._emit_to_app(event)

    def _say(self, text: str, choices: tuple[str, ...] = ()) -> None:
        self.transcript.append({"robot": text})
        self._emit(RobotSaid(text, choices))

    def _load(self) -> None:
        self._emit(Busy(True, self.loading))
        self.finish_loading.wait(STEP_WAIT_S)
        self._emit(KnowledgeShown(BELIEFS, ASSUMPTIONS))
        self._emit(RobotStatus("study"))
        self._emit(PlanShown(()))
        self._emit(Busy(False, self.loading))
        self.started.set()

    def _handle(self, text: str) -> None:
        self.transcript.append({"user": text})
        if self._pending_question:
            self._pending_question = False
            self._run_plan(("go to the kitchen", f"pick up {text}", "go to the study", "give it"))
        elif text == "bring me a cup":
            self._pending_question = True
            self._say(CUP_QUESTION, CUP_CHOICES)
        elif text == "go to the kitchen":
            self._run_plan(("go to the kitchen",))
        elif text == "patrol":
            self._run_plan(("go to the kitchen", "go to the bedroom", "go to the study"), True)
        elif text == "explode":
            raise RuntimeError("the planner fell over")
        else:
            self._say(f"Sorry, I don't know how to {text}.")

    def _run_plan(self, steps: tuple[str, ...], gated: bool = False) -> None:
        self._emit(PlanShown(tuple(StepView(i, text) for i, text in enumerate(steps))))
        for index, text in enumerate(steps):
            self._emit(StepStateChanged(index, StepState.RUNNING))
            self._emit(RobotStatus("study", (), text))
            if gated:
                self._wait_for_release()
            if self._stop.is_set():
                self._emit(StepStateChanged(index, StepState.FAILED))
                self._end(False, "Stopped, as you asked.")
                return
            self._emit(StepStateChanged(index, StepState.DONE))
        self._end(True, "Done.")

    def _wait_for_release(self) -> None:
        waited = 0.0
        while waited < STEP_WAIT_S and not self._stop.is_set():
            if self.release_step.acquire(timeout=0.01):
                return
            waited += 0.01

    def _end(self, success: bool, text: str) -> None:
        self.transcript.append({"robot": text})
        self._emit(TaskEnded(success, text))
        self._emit(RobotStatus("study"))

    def _write_transcript(self, path: Path) -> None:
        path.write_text(yaml.safe_dump({"world": "scripted", "turns": self.transcript}))
        self._say(f"Saved the session to {path}.")
