"""Log the simulated house, the robot and the dialogue to rerun: a .rrd file or a viewer.

The sim hands out plain data (sim/scene.py); this module turns it into rerun entities
at the paths in paths.py, on three timelines that only go forward (timeline.py). What
never moves (floors, walls, furniture, the robot's URDF, the camera's intrinsics) is
logged once as static data; what moves, by Transform3D when it moved (things.py,
robot_model.py, camera.py). One Recorder owns one RecordingStream, passed around,
never global. rerun-sdk is pinned (pyproject.toml): its API moves between releases.
"""

from __future__ import annotations

import threading
from collections.abc import Sequence
from pathlib import Path

import rerun as rr

from chatbot.telemetry.camera import CameraLog
from chatbot.telemetry.layout import default_blueprint
from chatbot.telemetry.paths import (
    APPLICATION_ID,
    DETECTIONS,
    EVENT_LOG,
    FLOORS,
    FURNITURE,
    HOUSE,
    PERSON_LINES,
    ROBOT_LINES,
    WALLS,
    WORLD,
)
from chatbot.telemetry.robot_model import RobotModel
from chatbot.telemetry.things import MovingThings, boxes
from chatbot.telemetry.timeline import Clock
from kb.robot import Detection, SkillOutcome
from sim.scene import BoxGeom, HouseScene, SceneFrame

FILE_BATCHING = rr.ChunkBatcherConfig(flush_tick=30.0, flush_num_bytes=4_000_000)
"""A file needs no live updates: big chunks, each compressed, each with one header (the
default 8 ms tick made a chunk of nearly every row, its header larger than its data:
2.6x the size). A crash loses at most the last 30 s of wall time."""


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


class Recorder:
    """Writes the house, frames, outcomes and dialogue of one session to one recording."""

    def __init__(self, stream: rr.RecordingStream) -> None:
        self.stream = stream
        self.lock = threading.Lock()  # frames arrive from the sim's thread
        self.clock = Clock()
        self.places: dict[str, BoxGeom] = {}
        """Floors and furniture by KB id, once the house is logged: where knowledge goes."""
        self._house: HouseScene | None = None
        self._things = MovingThings(stream)
        self._robot = RobotModel(stream)
        self._camera = CameraLog(stream)
        # The sim's frame: x east, y north, z up; logged before anything else.
        stream.log(WORLD, rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)

    @classmethod
    def to_file(cls, path: str | Path) -> Recorder:
        """Return a recorder saving to an .rrd file (created or overwritten)."""
        stream = rr.RecordingStream(APPLICATION_ID, batcher_config=FILE_BATCHING)
        stream.save(str(path), default_blueprint=default_blueprint())
        return cls(stream)

    @classmethod
    def spawn_viewer(cls) -> Recorder:
        """Return a recorder streaming to a freshly spawned rerun viewer."""
        stream = rr.RecordingStream(APPLICATION_ID)
        stream.spawn(default_blueprint=default_blueprint())
        return cls(stream)

    def log_house(self, scene: HouseScene) -> None:
        """Log what never moves (floors, walls, furniture, the robot model) as static.

        The same house again (/reset) is not logged again; another house (/world)
        replaces it: static data has one value for the whole recording.
        """
        with self.lock:
            self.places = {b.name: b for b in scene.boxes if b.kind in ("floor", "furniture")}
            if scene == self._house:
                return
            self._house = scene
            for path, kind in ((FLOORS, "floor"), (WALLS, "wall"), (FURNITURE, "furniture")):
                geoms = [b for b in scene.boxes if b.kind == kind]
                if geoms:
                    self.stream.log(path, boxes(geoms, labels=kind != "wall"), static=True)
            summary = f"house {scene.name}: {len(scene.boxes)} boxes"
            self.stream.log(HOUSE, rr.TextDocument(summary), static=True)
            self._robot.log_model(scene.robot_urdf)

    def log_frame(self, frame: SceneFrame) -> None:
        """Log one scene frame: robot pose and joints, things, doors, path, camera."""
        with self.lock:
            new_house = self.clock.at_frame(frame.time, frame.step)
            # stamped first: the clear of the old path is at the new house's time (a new
            # house's frames come from a new thread, whose rerun time was never set)
            self.clock.stamp(self.stream)
            if new_house:
                self._things.new_house()
            self._robot.log_pose(frame.robot_pose, frame.joints)
            self._things.log(frame)
            if frame.shot is not None:
                self._camera.log_shot(frame.shot, frame.robot_pose)
                self._log_detections(frame.shot.detections)

    def _log_detections(self, detections: Sequence[Detection]) -> None:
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

    def log_outcome(self, outcome: SkillOutcome) -> None:
        """Log how a step ended, as a line of the event log, at the latest frame's time."""
        with self.lock:
            self.clock.stamp(self.stream)
            level = rr.TextLogLevel.INFO if outcome.ok else rr.TextLogLevel.WARN
            text = (
                f"[{outcome.status.value}] {outcome.step.action}({', '.join(outcome.step.args)})"
                f" - {outcome.reason}"
            )
            self.stream.log(EVENT_LOG, rr.TextLog(text, level=level))

    def log_person(self, text: str) -> None:
        """Log a line the person said (typed), at the latest frame's time."""
        self._log_line(PERSON_LINES, text)

    def log_robot(self, text: str, *, warning: bool = False) -> None:
        """Log a line the robot said (``warning``: a failure), at the latest frame's time."""
        self._log_line(ROBOT_LINES, text, rr.TextLogLevel.WARN if warning else None)

    def _log_line(self, path: str, text: str, level: rr.TextLogLevel | None = None) -> None:
        if not text.strip():
            return
        with self.lock:
            self.clock.stamp(self.stream)
            self.stream.log(path, rr.TextLog(text, level=level or rr.TextLogLevel.INFO))

    def close(self) -> None:
        """Flush and close the recording (the .rrd is complete after this)."""
        self.stream.flush()
        self.stream.disconnect()


def _describe(d: Detection) -> str:
    words = [w for w in (d.size, d.colour, d.label) if w]
    where = d.on or d.near or d.room
    return f"{' '.join(words)} @ {where}"
