"""The robot protocol: how the executive (asp/) drives a robot (sim/ or a real one).

asp and sim never import each other; both import this module. A step is one ground
plan action with KB entity ids as arguments; an outcome says how it went, with the
observations made while it ran. Observations are what perception saw, in the robot's
own words (labels, places, sizes), never the simulator's hidden truth.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum
from typing import Protocol


class SkillStatus(StrEnum):
    """How a skill ended."""

    SUCCEEDED = "succeeded"
    """The skill did what the step asked."""
    FAILED = "failed"
    """The skill ran and did not achieve its effect (grasp slipped, path blocked)."""
    REFUSED = "refused"
    """The skill could not start: its preconditions do not hold in the world."""
    TIMEOUT = "timeout"
    """The skill ran past its time limit and was cut off."""
    STOPPED = "stopped"
    """The skill was interrupted by stop()."""
    LOST = "lost"
    """The robot itself is gone (its simulator died or froze, its connection broke):
    no later step can run, so the task ends at once, without retries."""


@dataclass(frozen=True)
class ObjectRef:
    """How the robot recognises the object a KB id stands for.

    Objects the robot only assumed, or similar objects sharing a label, have KB ids the
    perception system has never heard of; the executive says what to look for instead:
    the perception label (a type name for similar objects) and, where known, size and
    colour, so the robot picks the right one of several at a place.
    """

    id: str
    label: str
    size: str | None = None
    colour: str | None = None
    owner: str | None = None
    """The person it must belong to ("Alex's cup"): a personal thing of theirs."""


@dataclass(frozen=True)
class Step:
    """One ground plan action, e.g. Step("pickup", ("coke1", "cupboard", "hand")).

    ``refs`` describe the object ids among ``args`` (see ObjectRef); rooms, doors,
    furniture and people are named by their world ids, which the robot shares.
    """

    action: str
    args: tuple[str, ...]
    refs: tuple[ObjectRef, ...] = ()

    def ref(self, object_id: str) -> ObjectRef | None:
        """Return the ObjectRef for an object argument, or None if there is none."""
        return next((r for r in self.refs if r.id == object_id), None)


@dataclass(frozen=True)
class Detection:
    """One thing perception recognised.

    ``label`` is the perception label: a unique label for specific objects and people
    (their world id), the type name for similar objects (two apples share "apple"),
    which the KB tells apart by place and size.
    """

    label: str
    type: str
    room: str
    on: str | None = None
    """The furniture it stands on (objects) or None."""
    near: str | None = None
    """The furniture or place it is near (people), or None."""
    held_by: str | None = None
    """The person or robot holding it, or None."""
    position: tuple[float, float, float] = (0.0, 0.0, 0.0)
    size: str | None = None
    colour: str | None = None
    owner: str | None = None
    """Whose it is, for a personal thing perception knows by its own label (a name on
    Alex's cup); None for anything else."""


@dataclass(frozen=True)
class Observation:
    """What the robot sensed at one moment: where it is and what it saw."""

    time: float
    robot_room: str
    robot_near: str | None
    holding: tuple[str, ...] = ()
    """Labels of what the gripper holds."""
    detections: tuple[Detection, ...] = ()
    searched: tuple[str, ...] = ()
    """Places whose whole surface was in view: what is not detected there is not there."""
    doors: tuple[tuple[str, bool], ...] = ()
    """(door id, is open) for the doors in view."""


@dataclass(frozen=True)
class SkillOutcome:
    """The result of executing one step."""

    step: Step
    status: SkillStatus
    reason: str = ""
    observations: tuple[Observation, ...] = field(default_factory=tuple)
    duration_s: float = 0.0

    @property
    def ok(self) -> bool:
        return self.status is SkillStatus.SUCCEEDED


class Robot(Protocol):
    """What the executive needs from a robot."""

    def execute(self, step: Step, timeout_s: float) -> SkillOutcome:
        """Run one step to its end (or the timeout) and return how it went."""
        ...

    def observe(self) -> tuple[Observation, ...]:
        """Return the observations made since the last call (perception keeps running)."""
        ...

    def stop(self) -> None:
        """Interrupt the running step as soon as it is safe; thread-safe."""
        ...

    def close(self) -> None:
        """Release the simulator or the hardware connection."""
        ...
