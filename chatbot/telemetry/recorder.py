"""Log the simulated house and robot to rerun: a .rrd file or a live viewer.

The sim hands out plain data (sim/scene.py); this module turns it into rerun entities
at the paths below, on two timelines: ``sim`` (sim seconds) and ``step`` (the plan step
being executed). One Recorder owns one RecordingStream, passed around, never global.
rerun-sdk is pinned (pyproject.toml): its API moves between releases.
"""

from __future__ import annotations

import threading
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import rerun as rr

from chatbot.telemetry.layout import default_blueprint
from chatbot.telemetry.paths import (
    APPLICATION_ID,
    CAMERA_RGB,
    CAMERA_SEGMENTATION,
    DETECTIONS,
    DOORS,
    FLOORS,
    FURNITURE,
    HOUSE,
    OBJECTS,
    OUTCOME_LOG,
    PEOPLE,
    ROBOT_ARM,
    ROBOT_BASE,
    ROBOT_PATH,
    STEP_LOG,
    TIMELINE_SIM,
    TIMELINE_STEP,
    WALLS,
)
from kb.robot import Detection, SkillOutcome
from sim.scene import BoxGeom, CameraShot, HouseScene, SceneFrame

ROBOT_RADIUS = 0.28
ROBOT_HEIGHT = 0.4
PATH_EVERY_M = 0.05
"""The path grows by a point when the base has moved this far."""


class RecorderError(ValueError):
    """A recording that cannot be opened; the message is for a person."""


def open_recorder(mode: str) -> Recorder | None:
    """Return a Recorder for a ``--rerun`` mode: ``save:PATH``, ``spawn`` or ``off`` (None)."""
    if mode == "off":
        return None
    if mode == "spawn":
        return Recorder.spawn_viewer()
    if mode.startswith("save:") and len(mode) > len("save:"):
        path = Path(mode[len("save:") :])
        if not path.parent.is_dir():
            raise RecorderError(f"cannot save a recording in {path.parent}: no such folder")
        return Recorder.to_file(path)
    raise RecorderError(f"--rerun is save:PATH, spawn or off, not {mode!r}")


def _rgba(colour: Sequence[float]) -> list[int]:
    return [int(round(max(0.0, min(1.0, c)) * 255)) for c in colour]


class Recorder:
    """Writes the scene, frames and outcomes of one sim run to one recording."""

    def __init__(self, stream: rr.RecordingStream) -> None:
        self.stream = stream
        self._path: list[list[float]] = []
        self.lock = threading.Lock()  # frames arrive from the sim's thread
        self._class_ids: dict[str, int] = {}
        self.last_time = 0.0
        """The sim time of the latest frame, for events that carry no time of their own."""
        self.places: dict[str, BoxGeom] = {}
        """Floors and furniture by KB id, once the house is logged: where knowledge goes."""
        self.last_step = 0
        """The step count of the latest frame."""
        self._last_action = ""

    @classmethod
    def to_file(cls, path: str | Path) -> Recorder:
        """Return a recorder saving to an .rrd file (created or overwritten)."""
        stream = rr.RecordingStream(APPLICATION_ID)
        stream.save(str(path), default_blueprint=default_blueprint())
        return cls(stream)

    @classmethod
    def spawn_viewer(cls) -> Recorder:
        """Return a recorder streaming to a freshly spawned rerun viewer."""
        stream = rr.RecordingStream(APPLICATION_ID)
        stream.spawn(default_blueprint=default_blueprint())
        return cls(stream)

    def log_house(self, scene: HouseScene) -> None:
        """Log what never moves (floors, walls, furniture) as static boxes."""
        self.places = {b.name: b for b in scene.boxes if b.kind in ("floor", "furniture")}
        for path, kind in ((FLOORS, "floor"), (WALLS, "wall"), (FURNITURE, "furniture")):
            boxes = [b for b in scene.boxes if b.kind == kind]
            if boxes:
                self.stream.log(path, _boxes(boxes, labels=kind != "wall"), static=True)
        self.stream.log(
            HOUSE, rr.TextDocument(f"house {scene.name}: {len(scene.boxes)} boxes"), static=True
        )

    def log_frame(self, frame: SceneFrame) -> None:
        """Log one scene frame: robot pose, arm, objects, people, doors, camera."""
        with self.lock:
            self.last_time, self.last_step = frame.time, frame.step
            self.set_time(frame.time, frame.step)
            log = self.stream.log
            x, y, yaw = frame.robot_pose
            log(
                ROBOT_BASE,
                rr.Boxes3D(
                    centers=[[x, y, ROBOT_HEIGHT / 2]],
                    half_sizes=[[ROBOT_RADIUS, ROBOT_RADIUS, ROBOT_HEIGHT / 2]],
                    rotation_axis_angles=[rr.RotationAxisAngle(axis=[0, 0, 1], radians=yaw)],
                    colors=[[80, 80, 90, 255]],
                    labels=["robot"],
                ),
            )
            log(
                ROBOT_ARM,
                rr.LineStrips3D(
                    [list(map(list, frame.arm_points))], colors=[[240, 128, 25, 255]], radii=[0.02]
                ),
            )
            self._extend_path(x, y)
            objects = [t for t in frame.things if t.kind == "object"]
            people = [t for t in frame.things if t.kind == "person"]
            if objects:
                log(
                    OBJECTS,
                    rr.Boxes3D(
                        centers=[list(t.position) for t in objects],
                        half_sizes=[list(t.half_size) for t in objects],
                        quaternions=[rr.Quaternion(xyzw=list(t.orientation)) for t in objects],
                        colors=[_rgba(t.colour) for t in objects],
                        labels=[t.label for t in objects],
                    ),
                )
            else:
                log(OBJECTS, rr.Clear(recursive=False))
            if people:
                log(
                    PEOPLE,
                    rr.Boxes3D(
                        centers=[list(t.position) for t in people],
                        half_sizes=[list(t.half_size) for t in people],
                        colors=[_rgba(t.colour) for t in people],
                        labels=[t.label for t in people],
                    ),
                )
            if frame.doors:
                log(DOORS, _boxes(list(frame.doors), labels=True))
            if frame.action and frame.action != self._last_action:
                # Once per step, not once per frame: the log is for reading.
                log(STEP_LOG, rr.TextLog(frame.action, level=rr.TextLogLevel.INFO))
            self._last_action = frame.action
            if frame.shot is not None:
                self._log_shot(frame.shot)

    def _extend_path(self, x: float, y: float) -> None:
        if self._path and np.hypot(x - self._path[-1][0], y - self._path[-1][1]) < PATH_EVERY_M:
            return
        self._path.append([x, y, 0.02])
        if len(self._path) >= 2:
            self.stream.log(
                ROBOT_PATH,
                rr.LineStrips3D([self._path], colors=[[30, 144, 255, 255]], radii=[0.015]),
            )

    def _log_shot(self, shot: CameraShot) -> None:
        rgb = np.frombuffer(shot.rgb, dtype=np.uint8).reshape(shot.height, shot.width, 3)
        ids = np.frombuffer(shot.segmentation, dtype="<i4").reshape(shot.height, shot.width)
        names = dict(shot.class_names)
        classes = np.zeros(ids.shape, dtype=np.uint16)
        new_classes = False
        for body in np.unique(ids).tolist():
            name = names.get(body, "")
            if body < 0 or not name:
                continue
            if name not in self._class_ids:
                self._class_ids[name] = len(self._class_ids) + 1
                new_classes = True
            classes[ids == body] = self._class_ids[name]
        if new_classes:
            self.stream.log(
                CAMERA_SEGMENTATION,
                rr.AnnotationContext([(cid, name) for name, cid in self._class_ids.items()]),
                static=True,
            )
        self.stream.log(CAMERA_RGB, rr.Image(rgb))
        self.stream.log(CAMERA_SEGMENTATION, rr.SegmentationImage(classes))
        self.log_detections(shot.detections)

    def log_detections(self, detections: Sequence[Detection]) -> None:
        """Log detections as labelled points where perception put them."""
        if not detections:
            self.stream.log(DETECTIONS, rr.Clear(recursive=False))
            return
        self.stream.log(
            DETECTIONS,
            rr.Points3D(
                [list(d.position) for d in detections],
                labels=[_describe(d) for d in detections],
                colors=[[255, 220, 0, 255]] * len(detections),
                radii=[0.04] * len(detections),
            ),
        )

    def log_outcome(self, outcome: SkillOutcome, time: float, step: int) -> None:
        """Log how a step ended, on both timelines."""
        with self.lock:
            self.set_time(time, step)
            level = rr.TextLogLevel.INFO if outcome.ok else rr.TextLogLevel.WARN
            text = (
                f"{outcome.step.action}({', '.join(outcome.step.args)}): "
                f"{outcome.status.value} - {outcome.reason}"
            )
            self.stream.log(OUTCOME_LOG, rr.TextLog(text, level=level))

    def set_time(self, time: float, step: int) -> None:
        self.stream.set_time(TIMELINE_SIM, duration=time)
        self.stream.set_time(TIMELINE_STEP, sequence=step)

    def close(self) -> None:
        """Flush and close the recording (the .rrd is complete after this)."""
        self.stream.flush()
        self.stream.disconnect()


def _boxes(boxes: Sequence[BoxGeom], *, labels: bool) -> rr.Boxes3D:
    return rr.Boxes3D(
        centers=[list(b.centre) for b in boxes],
        half_sizes=[list(b.half_size) for b in boxes],
        colors=[_rgba(b.colour) for b in boxes],
        labels=[b.label or b.name for b in boxes] if labels else None,
    )


def _describe(d: Detection) -> str:
    words = [w for w in (d.size, d.colour, d.label) if w]
    where = d.on or d.near or d.room
    return f"{' '.join(words)} @ {where}"
