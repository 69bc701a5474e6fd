"""The chat's real backend: a RobotSession on the pybullet robot, behind ChatBackend.

Everything slow (loading the language models, building the house, planning) happens
in the session worker thread, never in the UI's: the first screen shows at once and
says what is still loading. Tasks run in their own thread inside the session, so the
worker stays free to answer "why?", take knowledge, or stop the robot mid-task.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import threading
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar

from chatbot.session import (
    BackendError,
    Busy,
    Emit,
    NotReady,
    PlanShown,
    RerunMode,
    RerunTarget,
    RobotSaid,
    SessionWorker,
    default_state_dir,
    describe_error,
)
from kb.world import default_world_path, load_world
from kb.worldspec import WorldError, WorldSpec
from sim.layout import SimError

# Loaded where they are used, in the worker: the parser's process starts only once this
# module is imported, and it is the slowest part of the start.
if TYPE_CHECKING:
    from concurrent.futures import Future

    from chatbot.engine import RobotSession
    from chatbot.nlu.pipeline import ParserProcess
    from chatbot.telemetry.late import LateRecording
    from kb.store import KnowledgeBase

LOADING_MODELS = "loading the language models"
BUILDING_HOUSE = "building the house"
LOADING_PLANNER = "loading the planner"
T = TypeVar("T")
WORLD_ADVICE = "Load another world with /world FILE, or /quit."
QUIT_ADVICE = "Type /quit, and start the chat again once that is fixed."

GREETING = (
    'I\'m ready. Tell me what to do, e.g. "bring me a coke" or '
    '"give Mary two apples". Type /help for the commands.'
)


def greeting_for(name: str | None) -> str:
    """Return the first robot line: the person knows who they are to the robot."""
    return f"Hi {name}! {GREETING}" if name else f"Hello! {GREETING}"


def make_backend(args: argparse.Namespace) -> SimBackend:
    """Return the backend for `semplan chat`'s checked options."""
    backend = SimBackend(
        world_path=args.world,
        kb_path=args.kb,
        rerun=args.rerun,
        speaker=args.speaker,
        models=getattr(args, "models", None),
        sim_output=sim_log_path(os.environ),
    )
    # The models are the slowest part of the start: they load while Textual draws.
    backend.start_loading()
    return backend


def sim_log_path(environ: Mapping[str, str]) -> Path | None:
    """Return the file the child processes (simulator, parser) print to during a chat.

    Never the terminal: pybullet's and torch's C prints would land on Textual's screen.
    """
    path = default_state_dir(environ) / "sim.log"
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError:
        return Path(os.devnull)
    return path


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
        sim_output: Path | None = None,
    ) -> None:
        """``sim_output``: where the simulator's and the parser's children print (None:
        stderr). Nothing starts until ``start_loading`` or ``start``."""
        self.world_path = world_path or default_world_path()
        self._kb_path = kb_path
        self.rerun = rerun
        self.speaker = speaker
        self.models = models
        self._emit: Emit = lambda event: None
        self._worker: SessionWorker | None = None
        self._session: RobotSession | None = None
        self._kb: KnowledgeBase | None = None
        self._parser: ParserProcess | None = None
        self._recorder: Any = None
        self._recording: LateRecording | None = None
        """What goes into the recording, kept until it opens (None: rerun is off)."""
        if rerun.mode is not RerunMode.OFF:
            from chatbot.telemetry.late import LateRecording

            self._recording = LateRecording()
        self._early_jobs: list[Callable[[], None]] = []
        """Jobs asked for before ``start`` (a line typed before the screen was up)."""
        self._world: WorldSpec | None = None
        self._boot_error: str | None = None
        """Why the start failed, until a world loads."""
        self._world_would_do = False
        """Whether loading another world is the way out of that failure."""
        self.sim_output = sim_output

    @property
    def kb_path(self) -> Path:
        """The KB file: the one given, or the default ($SEMPLAN_KB, XDG data home)."""
        if self._kb_path is None:
            from kb.store import default_kb_path

            self._kb_path = default_kb_path()
        return self._kb_path

    def start_loading(self) -> None:
        """Start loading the language models in their own process, if not yet started.

        Called as early as possible (before the screen is drawn): they take longest.
        """
        if self._parser is None:
            self._parser = start_parser(self.models, self.sim_output)

    # -- ChatBackend -------------------------------------------------------------------

    def start(self, emit: Emit) -> None:
        self.start_loading()
        if self._recording is not None:
            # every robot line goes into the recording as it is shown, once it is open
            emit = self._recording.wrap(emit)
        self._emit = emit
        self._worker = SessionWorker(emit)
        self._worker.start()
        self._worker.post(self._boot)
        for job in self._early_jobs:  # what the person typed before the start, in order
            self._worker.post(job)
        self._early_jobs.clear()

    def submit(self, text: str) -> None:
        def handle() -> None:
            self._record_person(text)
            self._require_session().handle(text)

        self._post(handle)

    def stop_task(self) -> None:
        self._record_person("/stop")
        session = self._session
        if session is not None and session.busy:
            # Kept as the line a transcript replays: "stop" once as many steps ended.
            from chatbot.engine import TurnRecord

            session.turns.append(TurnRecord("stop", after_steps=session.views.steps_done))
            session.stop()
            session.say("Stopping after the current step.")
        else:
            self._emit(RobotSaid("I'm not doing anything right now."))

    def explain(self) -> None:
        self._record_person("/why")
        self._post(lambda: self._require_session().handle("why?"))

    def _record_person(self, text: str) -> None:
        """Log what the person said to the recording (the robot's lines: start)."""
        if self._recording is not None:
            self._recording.person(text)

    def save_transcript(self, path: Path) -> None:
        self._record_person(f"/save {path}")

        def save() -> None:
            from chatbot.transcript_writer import save_transcript

            session = self._require_session()
            world = None if self.world_path == default_world_path() else self.world_path
            written = save_transcript(path, world, session.turns, session.tasks)
            session.say(f"I saved this conversation as {written}; `semplan replay` runs it.")

        self._post(save)

    def reset(self) -> None:
        # the person's commands too: the robot's "I start afresh" answers them
        self._record_person("/reset")
        self._post(lambda: self._rebuild(self.world_path, forget=True))

    def load_world(self, path: Path) -> None:
        self._record_person(f"/world {path}")
        self._post(lambda: self._rebuild(path, forget=True))

    def shutdown(self, timeout_s: float) -> None:
        session, self._session = self._session, None
        if session is not None:
            session.close(timeout_s)
        if self._parser is not None:
            # first: a start still waiting for the models ends at once, not at the timeout
            self._parser.close()
        if self._worker is not None:
            self._worker.close(timeout_s)
        if self._recording is not None:
            self._recording.close()
        if self._recorder is not None:
            with contextlib.suppress(Exception):
                self._recorder.close()
        if self._kb is not None:
            self._kb.close()

    # -- in the worker -----------------------------------------------------------------

    def _post(self, job: Callable[[], None]) -> None:
        if self._worker is None:
            self._early_jobs.append(job)
            return
        self._worker.post(job)

    def _require_session(self) -> RobotSession:
        if self._session is None:
            if self._boot_error is not None and self._world_would_do:
                raise NotReady(
                    f"I have no house to work in ({self._boot_error}); load one with /world FILE."
                )
            if self._boot_error is not None:
                raise NotReady(f"I could not start ({self._boot_error}). {QUIT_ADVICE}")
            raise NotReady("I'm still starting up; try again in a moment.")
        return self._session

    def _boot(self) -> None:
        """Get ready while the models load and the house is built, each in its own process.

        Here meanwhile: the recording, the KB, the planner and the session. The robot is
        ready when the slowest of the three is, not after all of them in turn.
        """
        self._emit(Busy(True, LOADING_MODELS))
        self._emit(Busy(True, BUILDING_HOUSE))
        building: Future[tuple[WorldSpec, Any]] | None = None
        try:
            world = load_world(self.world_path)
            building = _in_thread(lambda: (world, self._build_robot(world)))
            self._open_kb()
            self._emit(Busy(True, LOADING_PLANNER))
            import chatbot.engine  # noqa: F401  (clingo and the dialogue: while the rest load)

            self._emit(Busy(False, LOADING_PLANNER))
            built = building.result()
            self._emit(Busy(False, BUILDING_HOUSE))
            self._install(self.world_path, *built, forget=False)
            self._require_parser().wait_loaded()
        except Exception as error:
            session, self._session = self._session, None
            if session is not None:  # the house was built, the models did not load
                session.close()
            elif building is not None and building.exception() is None:
                building.result()[1].close()
            self._boot_error = describe_error(error)
            # another world helps only where this one was the trouble (not the models, or
            # a knowledge base another process holds)
            self._world_would_do = isinstance(error, WorldError | SimError)
            advice = WORLD_ADVICE if self._world_would_do else QUIT_ADVICE
            self._emit(BackendError(f"I could not start: {self._boot_error}. {advice}"))
            return
        finally:
            for what in (LOADING_PLANNER, BUILDING_HOUSE, LOADING_MODELS):
                self._emit(Busy(False, what))
        self._emit(RobotSaid(greeting_for(self._speaker_name())))
        # After whatever the person typed meanwhile: the first answer does not wait for it.
        self._post(self._open_recording)

    def _open_recording(self) -> None:
        """Open the rerun recording and replay into it what the session did so far."""
        recording = self._recording
        if recording is None or recording.attached or self._recorder is not None:
            return
        from chatbot.telemetry.recorder import open_recorder

        mode = "spawn" if self.rerun.mode is RerunMode.SPAWN else f"save:{self.rerun.path}"
        try:
            if self.rerun.path is not None:
                self.rerun.path.parent.mkdir(parents=True, exist_ok=True)
            self._recorder = open_recorder(mode)
        except Exception as error:
            recording.close()
            self._emit(
                BackendError(f"I cannot record this session ({describe_error(error)}); I go on.")
            )
            return
        recording.attach(self._recorder)
        if self.rerun.mode is RerunMode.SAVE:
            self._emit(RobotSaid(f"Recording to {self.rerun.path} (open it with `rerun`)."))

    def _rebuild(self, world_path: Path, *, forget: bool) -> None:
        """(Re)build the house and the session; keep the KB unless told to forget.

        A world file that cannot be read or built leaves the session as it was.
        """
        try:
            world = load_world(world_path)
            self._open_kb()
            self.start_loading()
            robot = self._build_robot(world)
        except (WorldError, SimError, OSError) as error:
            kept = "" if self._session is None else " I kept the house I had."
            self._emit(BackendError(f"I cannot use that world: {describe_error(error)}.{kept}"))
            return
        self._install(world_path, world, robot, forget=forget)
        self._boot_error = None
        self._emit(Busy(False, ""))  # nothing is loading any more, whatever was before
        self._session_say(f"I start afresh in {world.name.replace('_', ' ')}.")

    def _require_parser(self) -> ParserProcess:
        self.start_loading()
        assert self._parser is not None
        return self._parser

    def _session_say(self, text: str) -> None:
        if self._session is not None:
            self._session.say(text)

    def _speaker_name(self) -> str | None:
        """Return the name of whom the robot is talking to, as the KB knows them."""
        if self._kb is None:
            return None
        snapshot = self._kb.snapshot()
        entity = snapshot.entities.get(snapshot.speaker or "")
        return entity.name if entity is not None and entity.name else None

    def _open_kb(self) -> KnowledgeBase:
        if self._kb is None:
            from kb.store import KnowledgeBase

            # Held while the chat runs: another task on this KB is told who holds it.
            self._kb = KnowledgeBase(self.kb_path, exclusive=True)
        return self._kb

    def _build_robot(self, world: WorldSpec) -> Any:
        """Return the simulated robot for ``world``, its child's prints in the log file."""
        from sim.robot import SimRobot

        # The recording opens after the first answer: its inlet keeps frames till then.
        recording = self._recording
        sink = None if recording is None else recording.frame
        return SimRobot(world, frame_sink=sink, output=self.sim_output)

    def _install(self, world_path: Path, world: WorldSpec, robot: Any, *, forget: bool) -> None:
        """Make a session on ``robot``, closing the old one; the KB follows the world."""
        old, self._session = self._session, None
        if old is not None:
            old.close()
        kb = self._open_kb()
        if forget or kb.world_name != world.name:
            kb.reset(world)
        else:
            from kb.resume import wake_up

            # The house is built afresh: the robot wakes at its start, empty-handed.
            wake_up(kb, world.knowledge.robot)
        if self.speaker is not None:
            kb.set_speaker(self.speaker)
        listeners: tuple[Any, ...] = ()
        knowledge = None
        if self._recording is not None:
            self._recording.house(robot.house_scene)
            listeners = (self._recording.executive,)
            knowledge = self._recording.knowledge
        self.world_path, self._world = world_path, world
        from chatbot.engine import RobotSession

        # The parser may still be loading: its first parse waits for it.
        self._session = RobotSession(
            kb,
            self._require_parser(),
            robot,
            self._emit,
            listeners=listeners,
            knowledge_listener=knowledge,
        )
        self._emit(PlanShown(()))  # a new session has no plan yet
        self._session.views.show_knowledge()
        self._session.views.show_status()


def start_parser(models: Path | None, output: Path | None) -> ParserProcess:
    """Start the child process that loads the language models and then parses."""
    from chatbot.nlu.pipeline import ParserProcess

    return ParserProcess(models, output=output)


def _in_thread(job: Callable[[], T]) -> Future[T]:
    """Run ``job`` in a daemon thread and return its future (no pool to shut down)."""
    from concurrent.futures import Future

    future: Future[T] = Future()

    def run() -> None:
        try:
            future.set_result(job())
        except BaseException as error:
            future.set_exception(error)

    threading.Thread(target=run, name="semplan-build-house", daemon=True).start()
    return future
