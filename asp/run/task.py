"""The executive's working state for one task: the plan, where it is, what it cost.

Mutable on purpose and private to one ``Executive.run``: nothing here crosses a thread
or module boundary except through the frozen events and the Outcome built from it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from asp.actions import Assumed, fact_of
from asp.goals import Goal
from asp.result import PlanStep
from asp.run.events import Outcome, StepRef
from asp.run.report import Label, assumption_text, step_text
from kb.facts import Fact, Pred
from kb.snapshot import KnowledgeSnapshot


@dataclass(frozen=True)
class Limits:
    """How long a skill and a task may take, and how often the robot may replan."""

    step_timeout_s: float = 60.0
    task_timeout_s: float = 600.0
    watchdog_grace_s: float = 5.0
    max_replans: int = 25

    def __post_init__(self) -> None:
        if min(self.step_timeout_s, self.task_timeout_s) <= 0 or self.watchdog_grace_s < 0:
            raise ValueError("time limits must be positive")
        if self.max_replans < 0:
            raise ValueError("max_replans is a count, at least 0")


@dataclass
class Task:
    """One task in progress."""

    goal: Goal
    deadline: float
    snapshot: KnowledgeSnapshot
    """The KB as the task last saw it: after its own last write, or as read at the top
    of the loop. The executive reads this value, not the KB, between its writes."""
    plan: list[PlanStep] = field(default_factory=list)
    offset: int = 0
    """Index in ``plan`` of the next step."""
    steps_taken: int = 0
    replans: int = 0
    searched: list[str] = field(default_factory=list)
    failures: dict[str, int] = field(default_factory=dict)
    """Failed tries of each ground step (by its text) in this task."""
    minted: list[str] = field(default_factory=list)
    """Assumed instances this task put in the KB."""
    assumed: list[Fact] = field(default_factory=list)
    """Assumptions this task put in the KB."""
    missing: set[str] = field(default_factory=set)
    """Wanted keys whose instance turned out not to be where it was believed."""
    excluded: frozenset[str] = frozenset()
    """Things that met the goal before the task began: they do not count for it."""
    avoided: set[str] = field(default_factory=set)
    """Doors the robot could not pass in this task: plans go round them."""
    remembered: set[str] = field(default_factory=set)
    """Doors found blocked in an earlier task (KB beliefs): plans go round them while
    there is another way; with none, the robot tries them again."""
    instances: dict[str, tuple[str, ...]] = field(default_factory=dict)
    goal_words: str = ""
    looked_for: dict[str, list[str]] = field(default_factory=dict)
    """Person -> the places the robot looked for them in vain (they had moved)."""

    def costed(self, ended: Outcome, wall_s: float) -> Outcome:
        """Return ``ended`` with what the task cost: steps, replans, places searched."""
        return Outcome(
            ended.status,
            ended.reason,
            self.steps_taken,
            self.replans,
            tuple(self.searched),
            wall_s,
            ended.candidates,
        )

    @property
    def steps(self) -> list[PlanStep]:
        """Return the steps still to do, the next one first."""
        return self.plan[self.offset :]

    @property
    def plan_length(self) -> int:
        return len(self.plan)

    def set_plan(self, steps: list[PlanStep]) -> None:
        self.plan = list(steps)
        self.offset = 0

    def advance(self) -> None:
        self.offset += 1

    def ref_at(self, index: int, label: Label) -> StepRef:
        """Return the StepRef of remaining step ``index`` (0: the next one)."""
        step = self.plan[self.offset + index]
        return StepRef(
            self.offset + index, step.action, step.args, step_text(step.action, step.args, label)
        )

    def current_ref(self, label: Label) -> StepRef | None:
        return self.ref_at(0, label) if self.steps else None

    def refs(self, label: Label) -> tuple[StepRef, ...]:
        return tuple(
            StepRef(i, s.action, s.args, step_text(s.action, s.args, label))
            for i, s in enumerate(self.plan)
        )

    def constraints(self) -> dict[str, dict[Pred, str]]:
        """Return, for each instance the plan may use, what the goal asks of it."""
        found: dict[str, dict[Pred, str]] = {}
        for key, ids in self.instances.items():
            wanted = next((w for w in self.goal.wanted if w.key == key), None)
            if wanted is not None and wanted.constraints:
                for thing in ids:
                    found[thing] = dict(wanted.constraints)
        return found

    def keys_of(self, thing: str) -> set[str]:
        """Return the wanted keys ``thing`` may serve in the current plan."""
        return {key for key, ids in self.instances.items() if thing in ids}

    def premises(self, snapshot: KnowledgeSnapshot, label: Label) -> tuple[str, ...]:
        """Return, in words, the assumptions the rest of the plan rests on."""
        atoms: dict[str, Fact] = {}
        things = {a for s in self.steps for a in s.args}
        seen = snapshot.believed_facts()  # a guess seen true since is no assumption
        for step in self.steps:
            for atom in sorted(step.preconditions, key=str):
                if isinstance(atom, Assumed) and atom.fact not in seen:
                    atoms[str(atom.fact)] = atom.fact
        for fact in sorted(snapshot.assumed_facts()):
            if fact.pred in (Pred.IS_PLACED, Pred.IS_NEAR) and fact.args[0] in things:
                atoms[str(fact)] = fact
        return tuple(assumption_text(fact_of(f), label) for f in atoms.values())
