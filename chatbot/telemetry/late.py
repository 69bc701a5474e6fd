"""The recording's inlets, open before the recording is: what comes early is kept.

Importing rerun and opening a recording is 1-2 s of CPU on this machine (numpy, attrs
classes, the blueprint), and the chat's first answer does not need it. So the chat
opens it just after that answer, and hands the session these inlets from the start:
what the person and the robot say, the house, the sim's frames, the executive's and
the knowledge's news. Until ``attach`` they are kept in order; ``attach`` replays them
into the recorder, then passes everything straight on. The recording's timelines come
from the sim's clock, never the wall clock, so a replayed line lands where it would
have. This module does not import rerun: the recorder arrives ready-made.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from chatbot.session import BackendError, Emit, RobotSaid, SessionEvent, TaskEnded

if TYPE_CHECKING:
    from chatbot.telemetry.recorder import Recorder
    from kb.snapshot import KnowledgeSnapshot
    from sim.scene import HouseScene, SceneFrame

FRAMES_KEPT = 600
"""Frames kept before the recording opens (some seconds of a task); later ones are
dropped, the lines and events never."""

Inlet = Callable[[Any], None]


class LateRecording:
    """Entry points to one session's recording that work before it is open."""

    def __init__(self, frames_kept: int = FRAMES_KEPT) -> None:
        self._lock = threading.Lock()
        self._early: list[tuple[str, Any]] = []
        self._frames_kept = frames_kept
        self._early_frames = 0
        self.frames_dropped = 0
        self._inlets: dict[str, Inlet] | None = None
        self._closed = False

    @property
    def attached(self) -> bool:
        return self._inlets is not None

    def wrap(self, emit: Emit) -> Emit:
        """Return an emit that records each robot line (and error), then passes it on."""

        def emit_and_record(event: SessionEvent) -> None:
            if isinstance(event, RobotSaid | TaskEnded | BackendError):
                self._take("robot", event)
            emit(event)

        return emit_and_record

    def person(self, text: str) -> None:
        self._take("person", text)

    def house(self, scene: HouseScene) -> None:
        self._take("house", scene)

    def frame(self, frame: SceneFrame) -> None:
        self._take("frame", frame)

    def executive(self, event: Any) -> None:
        self._take("executive", event)

    def knowledge(self, snapshot: KnowledgeSnapshot) -> None:
        self._take("knowledge", snapshot)

    def attach(self, recorder: Recorder) -> None:
        """Replay what came so far into ``recorder``, in order; from now on, pass it on."""
        from chatbot.telemetry.dialogue import recording_emit
        from chatbot.telemetry.executive import ExecutiveRecorder
        from chatbot.telemetry.knowledge import KnowledgeRecorder

        inlets: dict[str, Inlet] = {
            "robot": recording_emit(recorder, lambda event: None),
            "person": recorder.log_person,
            "house": recorder.log_house,
            "frame": recorder.log_frame,
            "executive": ExecutiveRecorder(recorder),
            "knowledge": KnowledgeRecorder(recorder),
        }
        with self._lock:  # news arriving meanwhile waits, then comes after the replay
            for kind, item in self._early:
                inlets[kind](item)
            self._early.clear()
            self._inlets = inlets

    def close(self) -> None:
        """Keep nothing more (the recording is closed, or will never open)."""
        with self._lock:
            self._closed = True
            self._early.clear()
            self._inlets = None

    def _take(self, kind: str, item: Any) -> None:
        with self._lock:
            inlets = self._inlets
            if inlets is None:
                if self._closed:
                    return
                if kind == "frame":
                    if self._early_frames >= self._frames_kept:
                        self.frames_dropped += 1
                        return
                    self._early_frames += 1
                self._early.append((kind, item))
                return
        inlets[kind](item)
