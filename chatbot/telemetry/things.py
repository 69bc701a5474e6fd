"""What moves in the house: objects, people, doors, and the path the robot drove.

Each object and person is an entity of its own: its box is logged when it first
appears (or changes shape), then only a Transform3D when it moves, and a Clear when it
is gone. Doors are re-logged only when one opens or closes. The path is cut into
strips of at most PATH_STRIP points, each its own entity, so that a long drive costs
its length, not its length squared.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import rerun as rr

from chatbot.telemetry.paths import DOORS, OBJECTS, PEOPLE, ROBOT_PATH
from sim.scene import BoxGeom, SceneFrame, ThingPose

PATH_EVERY_M = 0.1
"""The path grows by a point when the base has moved this far."""
PATH_STRIP = 100
"""Points in one strip of the path before the next strip begins."""
POSE_DIGITS = 3
"""A thing that moved less than a millimetre (or 0.001 of a quaternion) stayed put."""


class MovingThings:
    """The moving part of one recording's house."""

    def __init__(self, stream: rr.RecordingStream) -> None:
        self.stream = stream
        self._shapes: dict[str, tuple[object, ...]] = {}
        self._poses: dict[str, tuple[float, ...]] = {}
        self._doors: tuple[BoxGeom, ...] | None = None
        self._strip: list[list[float]] = []
        self._strips = 0

    def log(self, frame: SceneFrame) -> None:
        """Log what moved in one frame (the caller has set the time)."""
        seen = set()
        for thing in frame.things:
            parent = OBJECTS if thing.kind == "object" else PEOPLE
            entity = f"{parent}/{thing.id}"
            seen.add(entity)
            self._log_thing(entity, thing)
        for entity in [e for e in self._shapes if e not in seen]:
            self.stream.log(entity, rr.Clear(recursive=False))
            del self._shapes[entity]
            self._poses.pop(entity, None)
        if frame.doors != self._doors:
            if frame.doors:
                self.stream.log(DOORS, boxes(frame.doors, labels=True))
            else:
                self.stream.log(DOORS, rr.Clear(recursive=False))
            self._doors = frame.doors
        self._extend_path(frame.robot_pose[0], frame.robot_pose[1])

    def new_house(self) -> None:
        """Forget the last house's path: the robot starts afresh somewhere."""
        if self._strip:
            self.stream.log(ROBOT_PATH, rr.Clear(recursive=True))
            # a strip of its own: the clear's time may be the first point's too
            self._strip, self._strips = [], self._strips + 1

    def _log_thing(self, entity: str, thing: ThingPose) -> None:
        shape = (thing.half_size, thing.colour, thing.label)
        if self._shapes.get(entity) != shape:
            self.stream.log(
                entity,
                rr.Boxes3D(
                    half_sizes=[list(thing.half_size)],
                    colors=[rgba(thing.colour)],
                    labels=[thing.label],
                ),
            )
            self._shapes[entity] = shape
        pose = tuple(round(v, POSE_DIGITS) for v in (*thing.position, *thing.orientation))
        if self._poses.get(entity) != pose:
            self.stream.log(
                entity,
                rr.Transform3D(
                    translation=list(thing.position),
                    quaternion=rr.Quaternion(xyzw=list(thing.orientation)),
                ),
            )
            self._poses[entity] = pose

    def _extend_path(self, x: float, y: float) -> None:
        if self._strip and math.dist((x, y), self._strip[-1][:2]) < PATH_EVERY_M:
            return
        if len(self._strip) >= PATH_STRIP:
            self._strip, self._strips = [self._strip[-1]], self._strips + 1
        self._strip.append([x, y, 0.02])
        if len(self._strip) >= 2:
            self.stream.log(
                f"{ROBOT_PATH}/{self._strips}",
                rr.LineStrips3D([self._strip], colors=[[30, 144, 255, 255]], radii=[0.015]),
            )


def rgba(colour: Sequence[float]) -> list[int]:
    return [int(round(max(0.0, min(1.0, c)) * 255)) for c in colour]


def boxes(geoms: Sequence[BoxGeom], *, labels: bool) -> rr.Boxes3D:
    return rr.Boxes3D(
        centers=[list(b.centre) for b in geoms],
        half_sizes=[list(b.half_size) for b in geoms],
        colors=[rgba(b.colour) for b in geoms],
        labels=[b.label or b.name for b in geoms] if labels else None,
    )
