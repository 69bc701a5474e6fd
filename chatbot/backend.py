"""The chat's real backend: a RobotSession on the pybullet robot, behind ChatBackend.

Everything slow (loading the language models, building the house, planning) happens
in the session worker thread, never in the UI's: the first screen shows at once and
says what is still loading. Tasks run in their own thread inside the session, so the
worker stays free to answer "why?", take knowledge, or stop the robot mid-task.
"""

from __future__ import annotations

import argparse
import contextlib
from pathlib import Path
from typing import Any

from chatbot.engine import RobotSession
from chatbot.session import (
    BackendError,
    Busy,
    Emit,
    RerunMode,
    RerunTarget,
    RobotSaid,
    SessionWorker,
)
from chatbot.transcript_writer import save_transcript
from kb.resume import wake_up
from kb.store import KnowledgeBase, default_kb_path
from kb.world import default_world_path, load_world
from kb.worldspec import WorldSpec

GREETING = (
    "Hello! I'm ready. Tell me what to do, e.g. \"bring me a coke\" or "
    '"give Mary two apples". Type /help for the commands.'
)


def make_backend(args: argparse.Namespace) -> SimBackend:
    """Return the backend for `semplan chat`'s checked options."""
    return SimBackend(
        world_path=args.world,
        kb_path=args.kb,
        rerun=args.rerun,
        speaker=args.speaker,
        models=getattr(args, "models", None),
    )


class SimBackend:
    """ChatBackend over the real stack: stanza, dialogue, clingo, executive, pybullet."""

    def __init__(
        self,
        *,
        world_path: Path | None,
        kb_path: Path | None,
        rerun: RerunTarget,
        speaker: str | None = None,
        models: Path | None = None,
    ) -> None:
        self.world_path = world_path or default_world_path()
        self.kb_path = kb_path if kb_path is not None else default_kb_path()
        self.rerun = rerun
        self.speaker = speaker
        self.models = models
        self._emit: Emit = lambda event: None
        self._worker: SessionWorker | None = None
        self._session: RobotSession | None = None
        self._kb: KnowledgeBase | None = None
        self._parser: Any = None
        self._recorder: Any = None
        self._world: WorldSpec | None = None

    # -- ChatBackend -------------------------------------------------------------------

    def start(self, emit: Emit) -> None:
        self._emit = emit
        self._worker = SessionWorker(emit)
        self._worker.start()
        self._worker.post(self._boot)

    def submit(self, text: str) -> None:
        self._post(lambda: self._require_session().handle(text))

    def stop_task(self) -> None:
        session = self._session
        if session is not None and session.busy:
            session.stop()
            session.say("Stopping after the current step.")
        else:
            self._emit(RobotSaid("I'm not doing anything right now."))

    def explain(self) -> None:
        self._post(lambda: self._require_session().handle("why?"))

    def save_transcript(self, path: Path) -> None:
        def save() -> None:
            session = self._require_session()
            world = None if self.world_path == default_world_path() else self.world_path
            written = save_transcript(path, world, session.turns, session.tasks)
            session.say(f"I saved this conversation as {written}; `semplan replay` runs it.")

        self._post(save)

    def reset(self) -> None:
        self._post(lambda: self._rebuild(self.world_path, forget=True))

    def load_world(self, path: Path) -> None:
        self._post(lambda: self._rebuild(path, forget=True))

    def shutdown(self, timeout_s: float) -> None:
        session, self._session = self._session, None
        if session is not None:
            session.close(timeout_s)
        if self._worker is not None:
            self._worker.close(timeout_s)
        if self._recorder is not None:
            with contextlib.suppress(Exception):
                self._recorder.close()
        if self._kb is not None:
            self._kb.close()

    # -- in the worker -----------------------------------------------------------------

    def _post(self, job: Any) -> None:
        if self._worker is None:
            self._emit(BackendError("the session has not started"))
            return
        self._worker.post(job)

    def _require_session(self) -> RobotSession:
        if self._session is None:
            raise RuntimeError("I'm still starting up; try again in a moment")
        return self._session

    def _boot(self) -> None:
        self._emit(Busy(True, "loading the language models"))
        from chatbot.nlu.pipeline import load_parser

        self._parser = load_parser(self.models)
        self._emit(Busy(True, "building the house"))
        self._recorder = self._open_recorder()
        self._rebuild(self.world_path, forget=False)
        self._emit(Busy(False, ""))
        if self._recorder is not None and self.rerun.mode is RerunMode.SAVE:
            self._emit(RobotSaid(f"Recording to {self.rerun.path} (open it with `rerun`)."))
        self._emit(RobotSaid(GREETING))

    def _open_recorder(self) -> Any:
        if self.rerun.mode is RerunMode.OFF:
            return None
        from chatbot.telemetry.recorder import open_recorder

        mode = "spawn" if self.rerun.mode is RerunMode.SPAWN else f"save:{self.rerun.path}"
        if self.rerun.path is not None:
            self.rerun.path.parent.mkdir(parents=True, exist_ok=True)
        return open_recorder(mode)

    def _rebuild(self, world_path: Path, *, forget: bool) -> None:
        """(Re)build the house and the session; keep the KB unless told to forget."""
        from sim.robot import SimRobot

        world = load_world(world_path)
        old, self._session = self._session, None
        if old is not None:
            old.close()
        if self._kb is None:
            # Held while the chat runs: another task on this KB is told who holds it.
            self._kb = KnowledgeBase(self.kb_path, exclusive=True)
        kb = self._kb
        if forget or kb.world_name != world.name:
            kb.reset(world)
        else:
            # The house is built afresh: the robot wakes at its start, empty-handed.
            wake_up(kb, world.knowledge.robot)
        if self.speaker is not None:
            kb.set_speaker(self.speaker)
        sink = self._recorder.log_frame if self._recorder is not None else None
        robot = SimRobot(world, frame_sink=sink)
        listeners: tuple[Any, ...] = ()
        knowledge = None
        if self._recorder is not None:
            from chatbot.telemetry import ExecutiveRecorder, KnowledgeRecorder

            self._recorder.log_house(robot.house_scene)
            listeners = (ExecutiveRecorder(self._recorder),)
            knowledge = KnowledgeRecorder(self._recorder)
        self.world_path, self._world = world_path, world
        self._session = RobotSession(
            kb, self._parser, robot, self._emit, listeners=listeners, knowledge_listener=knowledge
        )
        self._session.views.show_knowledge()
        self._session.views.show_status()
        if forget:
            self._session.say(f"I start afresh in {world.name.replace('_', ' ')}.")
