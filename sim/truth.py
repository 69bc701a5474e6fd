"""What is really in the simulated house: for checking transcripts, never for the robot.

The executive only ever learns about the world through observations; a replayed
transcript checks its expectations ("Jamie holds a coke") against this ground truth.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class TrueThing:
    """An object or a person as it really is now."""

    id: str
    type: str
    kind: str
    """"object" or "person"."""
    on: str | None = None
    """The furniture an object rests on."""
    held_by: str | None = None
    """Who holds an object: a person's id or the robot's."""
    colour: str | None = None
    size: str | None = None
    """An object's colour and size class as the world gives them (None: not given)."""


@dataclass(frozen=True)
class Truth:
    things: tuple[TrueThing, ...]
    robot_room: str
    robot_near: str | None

    def held_by(self, holder: str) -> tuple[TrueThing, ...]:
        """Return the objects ``holder`` holds, sorted by id."""
        return tuple(t for t in self.things if t.held_by == holder)

    def placed_on(self, place: str) -> tuple[TrueThing, ...]:
        """Return the objects resting on ``place`` (not held), sorted by id."""
        return tuple(t for t in self.things if t.on == place and t.held_by is None)
