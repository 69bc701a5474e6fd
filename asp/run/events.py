"""What the executive tells whoever listens: the TUI, rerun, the transcript recorder.

Every event is a small frozen dataclass with plain fields and a ``to_json()`` whose
``"event"`` names its kind; a listener is any callable taking an event, passed to the
executive (no global registry). The run ends with an ``Outcome``, which is not an event
but travels the same way in JSON.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from enum import StrEnum
from typing import Any, ClassVar

from asp.actions import Atom


@dataclass(frozen=True)
class StepRef:
    """One step of the plan being executed: its place in the plan, action and text."""

    index: int
    action: str
    args: tuple[str, ...]
    text: str = ""
    """The step as a person reads it ("go to the kitchen table")."""

    def __post_init__(self) -> None:
        if self.index < 0:
            raise ValueError(f"a step index is at least 0, got {self.index}")
        if not self.action:
            raise ValueError("a step needs an action")

    def __str__(self) -> str:
        return f"{self.action}({','.join(self.args)})"

    def to_json(self) -> dict[str, Any]:
        return {
            "index": self.index,
            "action": self.action,
            "args": list(self.args),
            "text": self.text,
        }


def _atoms(atoms: tuple[Atom, ...]) -> list[str]:
    return [str(a) for a in atoms]


class _Event:
    kind: ClassVar[str]

    def fields_json(self) -> dict[str, Any]:
        raise NotImplementedError

    def to_json(self) -> dict[str, Any]:
        """Return {"event": kind, ...fields} with only JSON types inside."""
        return {"event": self.kind, **self.fields_json()}


@dataclass(frozen=True)
class Planned(_Event):
    """The first plan of a task, with the assumptions it rests on."""

    kind: ClassVar[str] = "planned"
    plan: tuple[StepRef, ...]
    assumptions: tuple[str, ...] = ()
    planning_s: float = 0.0

    def fields_json(self) -> dict[str, Any]:
        return {
            "plan": [s.to_json() for s in self.plan],
            "assumptions": list(self.assumptions),
            "planning_s": round(self.planning_s, 4),
        }


@dataclass(frozen=True)
class StepStarted(_Event):
    """The robot began a step (``attempt`` counts from 1; 2 is a retry)."""

    kind: ClassVar[str] = "step_started"
    step: StepRef
    attempt: int = 1

    def fields_json(self) -> dict[str, Any]:
        return {"step": self.step.to_json(), "attempt": self.attempt}


@dataclass(frozen=True)
class StepDone(_Event):
    """A step ended well and its expected effects were observed."""

    kind: ClassVar[str] = "step_done"
    step: StepRef
    duration_s: float = 0.0

    def fields_json(self) -> dict[str, Any]:
        return {"step": self.step.to_json(), "duration_s": round(self.duration_s, 3)}


@dataclass(frozen=True)
class StepFailed(_Event):
    """A step ended badly; ``status`` is the robot's SkillStatus value."""

    kind: ClassVar[str] = "step_failed"
    step: StepRef
    status: str
    reason: str
    attempt: int = 1

    def fields_json(self) -> dict[str, Any]:
        return {
            "step": self.step.to_json(),
            "status": self.status,
            "reason": self.reason,
            "attempt": self.attempt,
        }


@dataclass(frozen=True)
class Observed(_Event):
    """What one step's observations changed in the KB."""

    kind: ClassVar[str] = "observed"
    step: StepRef | None
    seen: tuple[str, ...] = ()
    """KB ids of the things detected."""
    new: tuple[str, ...] = ()
    """KB ids minted for things never seen before."""
    gone: tuple[str, ...] = ()
    """Facts shown false (an object missing from a searched place)."""
    searched: tuple[str, ...] = ()

    def fields_json(self) -> dict[str, Any]:
        return {
            "step": None if self.step is None else self.step.to_json(),
            "seen": list(self.seen),
            "new": list(self.new),
            "gone": list(self.gone),
            "searched": list(self.searched),
        }


class ConflictKind(StrEnum):
    """Why the plan no longer fits what the robot believes."""

    PRECONDITION = "precondition"
    """A step's precondition no longer holds (and no earlier step brings it about)."""
    EFFECT = "effect"
    """A step ended without one of its expected effects."""


@dataclass(frozen=True)
class Conflict(_Event):
    """A plan step no longer fits the beliefs; ``later`` when it is not the next step."""

    kind: ClassVar[str] = "conflict"
    step: StepRef
    facts: tuple[Atom, ...]
    later: bool
    conflict: ConflictKind = ConflictKind.PRECONDITION
    reason: str = ""

    def fields_json(self) -> dict[str, Any]:
        return {
            "step": self.step.to_json(),
            "facts": _atoms(self.facts),
            "later": self.later,
            "conflict": self.conflict.value,
            "reason": self.reason,
        }


@dataclass(frozen=True)
class Opportunity(_Event):
    """Something newly seen may serve the goal better than the plan's choice."""

    kind: ClassVar[str] = "opportunity"
    thing: str
    serves: str
    instead_of: str
    adopted: bool
    words: str = ""
    """The thing seen as a person says it ("a beer on the cupboard"), never its id."""

    def fields_json(self) -> dict[str, Any]:
        return {
            "thing": self.thing,
            "serves": self.serves,
            "instead_of": self.instead_of,
            "adopted": self.adopted,
            "words": self.words,
        }


@dataclass(frozen=True)
class Assumed(_Event):
    """The robot assumed a fact to have somewhere to look (or was told it)."""

    kind: ClassVar[str] = "assumed"
    fact: Atom
    place: str | None
    source: str

    def fields_json(self) -> dict[str, Any]:
        return {"fact": str(self.fact), "place": self.place, "source": self.source}


@dataclass(frozen=True)
class Replanned(_Event):
    """A new plan replaced the rest of the old one, for ``reason``."""

    kind: ClassVar[str] = "replanned"
    reason: str
    plan: tuple[StepRef, ...]
    planning_s: float = 0.0
    searching: bool = False
    """A search goes on: the thing was not where assumed, the plan looks elsewhere
    (the reason says both, in one line)."""

    def fields_json(self) -> dict[str, Any]:
        return {
            "reason": self.reason,
            "plan": [s.to_json() for s in self.plan],
            "planning_s": round(self.planning_s, 4),
            "searching": self.searching,
        }


@dataclass(frozen=True)
class GoalReached(_Event):
    """The goal holds in what the robot believes."""

    kind: ClassVar[str] = "goal_reached"
    reason: str = ""

    def fields_json(self) -> dict[str, Any]:
        return {"reason": self.reason}


@dataclass(frozen=True)
class GoalFailed(_Event):
    """The task was given up; ``reason`` is for a person and names the false premise."""

    kind: ClassVar[str] = "goal_failed"
    reason: str

    def fields_json(self) -> dict[str, Any]:
        return {"reason": self.reason}


@dataclass(frozen=True)
class Stopped(_Event):
    """The task was stopped (by the user, or because the robot stopped answering)."""

    kind: ClassVar[str] = "stopped"
    reason: str

    def fields_json(self) -> dict[str, Any]:
        return {"reason": self.reason}


ExecutiveEvent = (
    Planned
    | StepStarted
    | StepDone
    | StepFailed
    | Observed
    | Conflict
    | Opportunity
    | Assumed
    | Replanned
    | GoalReached
    | GoalFailed
    | Stopped
)

Listener = Callable[[ExecutiveEvent], None]
"""Anything that wants the events: called in the executive's thread, must not block."""


class OutcomeStatus(StrEnum):
    """How a task ended."""

    REACHED = "reached"
    """The goal holds."""
    FAILED = "failed"
    """The robot gave up: a step failed for good, or nowhere was left to look."""
    STOPPED = "stopped"
    """The user stopped the task (or changed it)."""
    TIMEOUT = "timeout"
    """The task ran out of time, or a skill hung and was cut off."""
    REJECTED = "rejected"
    """The command could not become a goal (``reason`` says why, maybe a question)."""


@dataclass(frozen=True)
class Outcome:
    """The end of one task: how it went and what it cost."""

    status: OutcomeStatus
    reason: str
    steps_taken: int = 0
    """Robot actions executed, retries included."""
    replans: int = 0
    searched: tuple[str, ...] = ()
    """Places searched during the task, in the order they were searched."""
    wall_s: float = 0.0
    candidates: tuple[str, ...] = ()
    """For a rejected command that is ambiguous: the ids to choose from."""

    def __post_init__(self) -> None:
        if self.steps_taken < 0 or self.replans < 0:
            raise ValueError("steps and replans are counts, at least 0")
        if not self.reason:
            raise ValueError("an outcome needs a reason for a person")

    @property
    def ok(self) -> bool:
        return self.status is OutcomeStatus.REACHED

    def to_json(self) -> dict[str, Any]:
        return {
            "outcome": self.status.value,
            "reason": self.reason,
            "steps_taken": self.steps_taken,
            "replans": self.replans,
            "searched": list(self.searched),
            "wall_s": round(self.wall_s, 3),
            "candidates": list(self.candidates),
        }
