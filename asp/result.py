"""What the planner hands back: a status, the steps with their facts, and statistics."""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any

from asp.actions import Atom, State
from kb.snapshot import Assumption


class PlanStatus(StrEnum):
    """How a planning request ended."""

    SOLVED = "solved"
    """A plan of minimal length was found (it may be empty: the goal already holds)."""
    UNSOLVABLE = "unsolvable"
    """No plan exists from what the robot knows; ``explanation`` says what is missing."""
    TIMEOUT = "timeout"
    """The time limit passed, or the planner was interrupted, before a plan was found."""
    ERROR = "error"
    """The request could not be planned at all (bad input, an internal fault)."""


@dataclass(frozen=True)
class PlanStep:
    """One step: the ground action, its facts, and the state expected after it."""

    t: int
    action: str
    args: tuple[str, ...]
    preconditions: frozenset[Atom]
    absent: frozenset[Atom]
    add: frozenset[Atom]
    delete: frozenset[Atom]
    expected_state_after: State = field(repr=False)

    def __post_init__(self) -> None:
        if self.t < 1:
            raise ValueError("steps are numbered from 1")
        if self.add & self.delete:
            raise ValueError(f"step {self.t} adds and deletes the same facts")

    def to_json(self) -> dict[str, Any]:
        return {"t": self.t, "action": self.action, "args": list(self.args)}

    def __str__(self) -> str:
        return f"{self.action}({','.join(self.args)})"


@dataclass(frozen=True)
class PlanStats:
    """Where the time went; horizon is the plan length tried last (in planning steps:
    room to room, a trip through several doors is one)."""

    time_s: float = 0.0
    ground_s: float = 0.0
    solve_s: float = 0.0
    prepare_s: float = 0.0
    """Goal generation and Algorithm 1, before clingo is called."""
    horizon: int = 0
    atoms: int = 0
    rules: int = 0
    interrupted: bool = False
    room_travel: bool = False
    """Trips were planned room to room (large houses), then expanded door by door."""
    optimal: bool = True
    """False when the time limit cut the choice of trips short: the best plan found."""
    proved_shortest: bool = False
    """No shorter plan exists: always door by door; room to room only once the planner
    was asked to prove it (Planner(prove=True), ``semplan plan --prove``) and could."""

    def to_json(self) -> dict[str, Any]:
        return {
            "time_s": round(self.time_s, 4),
            "ground_s": round(self.ground_s, 4),
            "solve_s": round(self.solve_s, 4),
            "prepare_s": round(self.prepare_s, 4),
            "horizon": self.horizon,
            "atoms": self.atoms,
            "rules": self.rules,
            "interrupted": self.interrupted,
            "room_travel": self.room_travel,
            "optimal": self.optimal,
            "proved_shortest": self.proved_shortest,
        }


@dataclass(frozen=True)
class PlanResult:
    """The outcome of one planning request."""

    status: PlanStatus
    steps: tuple[PlanStep, ...] = ()
    assumptions: tuple[Assumption, ...] = ()
    """Assumptions the plan relies on that the robot made for it (Algorithm 1)."""
    explanation: str = ""
    stats: PlanStats = field(default_factory=PlanStats)

    def __post_init__(self) -> None:
        if self.status is not PlanStatus.SOLVED and self.steps:
            raise ValueError("only a solved result has steps")
        if self.status is not PlanStatus.SOLVED and not self.explanation:
            raise ValueError(f"a {self.status.value} result needs an explanation")
        if [s.t for s in self.steps] != list(range(1, len(self.steps) + 1)):
            raise ValueError("steps must be numbered 1, 2, ... in order")

    @property
    def solved(self) -> bool:
        return self.status is PlanStatus.SOLVED

    def to_json(self) -> dict[str, Any]:
        """Return the plan JSON of DESIGN.md (with "message" unless solved)."""
        data: dict[str, Any] = {
            "status": self.status.value,
            "steps": [s.to_json() for s in self.steps],
            "assumptions": [
                {"fact": [a.fact.pred.value, *a.fact.args], "source": a.source.value}
                for a in self.assumptions
            ],
            "stats": self.stats.to_json(),
        }
        if self.status is not PlanStatus.SOLVED:
            data["message"] = self.explanation
        return data
