"""The boundary between the chat UI and the robot's session (no Textual here).

The app talks to a ``ChatBackend``: it hands it user lines and session commands, and
the backend reports every update as a ``SessionEvent`` through the ``emit`` callback it
got in ``start``, from its own worker thread. Events are a closed set of frozen
dataclasses with plain-text fields, so the UI never sees planner or KB types and a
test double can script a whole session.
"""

from __future__ import annotations

import queue
import threading
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from datetime import datetime
from enum import StrEnum
from pathlib import Path
from typing import Protocol


class StepState(StrEnum):
    """Where one plan step stands."""

    PENDING = "pending"
    """Not started yet."""
    RUNNING = "running"
    """The robot is executing it now."""
    DONE = "done"
    """Executed, and its effects were observed."""
    FAILED = "failed"
    """Executed, and it did not achieve its effect (or it was stopped)."""
    REPLACED = "replaced"
    """Dropped by a replan: a new plan took over from here."""


def _require_text(value: str, what: str) -> None:
    if not isinstance(value, str) or not value.strip():
        raise ValueError(f"{what} must be non-empty text, got {value!r}")


@dataclass(frozen=True)
class StepView:
    """One plan step as a person reads it, e.g. ``StepView(0, "go to the kitchen")``."""

    index: int
    text: str
    status: StepState = StepState.PENDING

    def __post_init__(self) -> None:
        if self.index < 0:
            raise ValueError(f"step index must be >= 0, got {self.index}")
        _require_text(self.text, "step text")


@dataclass(frozen=True)
class RobotSaid:
    """The robot says something; with ``choices`` it is a question offering them."""

    text: str
    choices: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        _require_text(self.text, "robot text")
        for choice in self.choices:
            _require_text(choice, "a choice")
        if len(set(self.choices)) != len(self.choices):
            raise ValueError(f"choices must differ, got {self.choices!r}")


@dataclass(frozen=True)
class PlanShown:
    """A new plan (or an empty one: no plan); it replaces the one shown."""

    steps: tuple[StepView, ...]

    def __post_init__(self) -> None:
        indices = [step.index for step in self.steps]
        if indices != list(range(len(indices))):
            raise ValueError(f"plan steps must be numbered 0..n-1 in order, got {indices}")


@dataclass(frozen=True)
class StepStateChanged:
    """Step ``index`` of the plan shown moved to ``status``."""

    index: int
    status: StepState

    def __post_init__(self) -> None:
        if self.index < 0:
            raise ValueError(f"step index must be >= 0, got {self.index}")


@dataclass(frozen=True)
class KnowledgeShown:
    """What the robot believes (it saw) and what it only assumes (told or guessed)."""

    beliefs: tuple[str, ...]
    assumptions: tuple[str, ...]


@dataclass(frozen=True)
class RobotStatus:
    """Where the robot is, what it holds, and the step it is on (None when idle)."""

    place: str
    holding: tuple[str, ...] = ()
    step: str | None = None

    def __post_init__(self) -> None:
        _require_text(self.place, "robot place")


@dataclass(frozen=True)
class BackendError:
    """Something went wrong in the backend; the session goes on."""

    text: str

    def __post_init__(self) -> None:
        _require_text(self.text, "error text")


@dataclass(frozen=True)
class Busy:
    """The backend started (``is_busy``) or finished a long job, e.g. loading models."""

    is_busy: bool
    what: str = ""

    def __post_init__(self) -> None:
        if self.is_busy:
            _require_text(self.what, "what the backend is busy with")


@dataclass(frozen=True)
class TaskEnded:
    """The current task ended: reached its goal (``success``) or gave up, with why."""

    success: bool
    text: str

    def __post_init__(self) -> None:
        _require_text(self.text, "task outcome text")


SessionEvent = (
    RobotSaid
    | PlanShown
    | StepStateChanged
    | KnowledgeShown
    | RobotStatus
    | BackendError
    | Busy
    | TaskEnded
)
SESSION_EVENT_TYPES: tuple[type, ...] = (
    RobotSaid,
    PlanShown,
    StepStateChanged,
    KnowledgeShown,
    RobotStatus,
    BackendError,
    Busy,
    TaskEnded,
)

Emit = Callable[[SessionEvent], None]


class ChatBackend(Protocol):
    """What the chat app drives: the dialogue, planner, executive and robot behind it.

    Every method but ``shutdown`` returns at once: the work is queued to the backend's
    worker thread and its results (and errors, as ``BackendError``) come back through
    ``emit``. The methods are called from the UI thread only.
    """

    def start(self, emit: Emit) -> None:
        """Start the worker; it calls ``emit`` from its own thread for every update."""
        ...

    def submit(self, text: str) -> None:
        """Queue a user line: a command, or the answer to the question last asked."""
        ...

    def stop_task(self) -> None:
        """Stop the current task as soon as it is safe (the robot halts, no replan)."""
        ...

    def explain(self) -> None:
        """Queue an explanation of what the robot is doing and why (/why)."""
        ...

    def save_transcript(self, path: Path) -> None:
        """Queue writing the session so far as a transcript `semplan replay` runs."""
        ...

    def reset(self) -> None:
        """Queue forgetting the session: stop, reload the world's start knowledge."""
        ...

    def load_world(self, path: Path) -> None:
        """Queue stopping and starting over in the world file at ``path``."""
        ...

    def shutdown(self, timeout_s: float) -> None:
        """Stop the robot, keep the KB consistent, end the worker; waits up to timeout_s."""
        ...


class NotReady(RuntimeError):
    """The session cannot take this yet (no house to work in): said as it is, no alarm."""


class SessionWorker:
    """A thread that runs queued jobs in order, reporting a job's exception as BackendError.

    A backend can use it to keep its promise that every method returns at once: the
    method posts a job, the worker runs it, and a failing job costs one error message,
    never the session.
    """

    def __init__(self, emit: Emit, *, name: str = "semplan-session") -> None:
        self._emit = emit
        self._jobs: queue.SimpleQueue[Callable[[], None] | None] = queue.SimpleQueue()
        self._thread = threading.Thread(target=self._run, name=name, daemon=True)
        self._closed = False

    def start(self) -> None:
        self._thread.start()

    def post(self, job: Callable[[], None]) -> None:
        """Queue ``job``; raise RuntimeError once the worker is closed."""
        if self._closed:
            raise RuntimeError("the session has ended")
        self._jobs.put(job)

    def close(self, timeout_s: float) -> bool:
        """Let the queued jobs finish and end the thread; return False if it is still busy."""
        self._closed = True
        self._jobs.put(None)
        if self._thread.is_alive():
            self._thread.join(timeout_s)
        return not self._thread.is_alive()

    def _run(self) -> None:
        while (job := self._jobs.get()) is not None:
            try:
                job()
            except NotReady as error:  # the person's next step, not a fault
                self._emit(BackendError(describe_error(error)))
            except Exception as error:  # any failure is one message, never the session's end
                self._emit(BackendError(f"Something went wrong: {describe_error(error)}"))


def describe_error(error: BaseException) -> str:
    """Return an exception as one line for a person: its message, or its type if empty."""
    text = " ".join(str(error).split())
    return text or type(error).__name__


class RerunMode(StrEnum):
    """Where the session's rerun stream goes."""

    SPAWN = "spawn"
    """A live viewer, started for the session."""
    SAVE = "save"
    """A .rrd recording file."""
    OFF = "off"
    """No rerun logging."""


@dataclass(frozen=True)
class RerunTarget:
    """The parsed ``--rerun`` option: a mode, and the file for SAVE."""

    mode: RerunMode
    path: Path | None = None

    def __post_init__(self) -> None:
        if (self.mode is RerunMode.SAVE) != (self.path is not None):
            raise ValueError("a rerun recording needs a file, and only a recording has one")


def parse_rerun_option(text: str) -> RerunTarget:
    """Return the target for ``spawn``, ``off`` or ``save:PATH``; ValueError otherwise."""
    mode, colon, rest = text.strip().partition(":")
    if mode == RerunMode.SAVE and colon and rest.strip():
        return RerunTarget(RerunMode.SAVE, Path(rest.strip()).expanduser())
    if mode in (RerunMode.SPAWN, RerunMode.OFF) and not colon:
        return RerunTarget(RerunMode(mode))
    raise ValueError(f"--rerun takes spawn, off or save:PATH, not {text!r}")


def default_state_dir(environ: Mapping[str, str]) -> Path:
    """Return $XDG_STATE_HOME/semplan, or ~/.local/state/semplan: what the chat keeps."""
    state_home = environ.get("XDG_STATE_HOME", "").strip()
    base = Path(state_home) if state_home else Path.home() / ".local" / "state"
    return base / "semplan"


def default_recordings_dir(environ: Mapping[str, str]) -> Path:
    """Return $XDG_STATE_HOME/semplan/recordings, or ~/.local/state/semplan/recordings."""
    return default_state_dir(environ) / "recordings"


def session_recording_target(environ: Mapping[str, str], now: datetime) -> RerunTarget:
    """Return the default target: one recording per session, named by its start time."""
    name = f"session-{now:%Y%m%d-%H%M%S}.rrd"
    return RerunTarget(RerunMode.SAVE, default_recordings_dir(environ) / name)
