"""SimRobot: the kb.robot.Robot protocol over a Sim in a child process or a thread.

The default host is a child process (sim/process.py): pybullet holds the GIL while it
steps and renders, and in a thread beside the chat's event loop it stalled that loop
past 50 ms (benchmarks/sim_stall_bench.py). ThreadSimRobot stays for tests and tools
that need the Sim in-process. In both, execute() blocks until the step ends (the
executive calls it from its own thread), observe() drains what perception recorded,
even while a step runs, and stop() sets a flag the physics loop checks every tick.
"""

from __future__ import annotations

import queue
import threading
from collections.abc import Callable
from concurrent.futures import Future
from enum import StrEnum
from pathlib import Path
from typing import TYPE_CHECKING, Any

from kb.robot import Observation, SkillOutcome, SkillStatus, Step
from kb.worldspec import WorldSpec
from sim.layout import SimError
from sim.process import SimProcessRobot, Watchdog
from sim.scene import FrameSink, HouseScene
from sim.script import Script
from sim.truth import Truth

if TYPE_CHECKING:
    from sim.engine import Sim

Job = Callable[["Sim"], Any]


class Host(StrEnum):
    PROCESS = "process"
    THREAD = "thread"


class SimRobot:
    """The simulated robot, hosted in a child process (default) or a worker thread."""

    def __init__(
        self,
        world: WorldSpec,
        script: Script | None = None,
        *,
        frame_sink: FrameSink | None = None,
        host: Host | str = Host.PROCESS,
        watchdog: Watchdog | None = None,
        output: Path | None = None,
    ) -> None:
        """Build the house; raise SimError (naming the problem) if it cannot be built.

        ``watchdog`` bounds how long a child process may be silent or stalled;
        ``output`` is the file a child process's own prints go to (None: stderr).
        """
        if not world.geometry:
            raise SimError(
                f"the world {world.name!r} is for planning alone: its rooms, doors and furniture"
                " have no places (x, y, at, size), which the simulator needs to build them"
                " (`semplan plan --world` takes it)"
            )
        self._impl: SimProcessRobot | ThreadSimRobot
        if Host(host) is Host.PROCESS:
            self._impl = SimProcessRobot(
                world, script, frame_sink=frame_sink, watchdog=watchdog, output=output
            )
        else:
            if script is not None and script.sim_faults():
                kinds = ", ".join(sorted({e.do.value for e in script.sim_faults()}))
                raise SimError(f"{kinds} can only happen to a simulator in its own process")
            self._impl = ThreadSimRobot(world, script, frame_sink=frame_sink)
        self.house_scene: HouseScene = self._impl.house_scene

    def execute(self, step: Step, timeout_s: float) -> SkillOutcome:
        return self._impl.execute(step, timeout_s)

    def observe(self) -> tuple[Observation, ...]:
        return self._impl.observe()

    def truth(self) -> Truth:
        """Return what is really in the house (for checking transcripts, not for planning)."""
        return self._impl.truth()

    def stop(self) -> None:
        self._impl.stop()

    def close(self) -> None:
        self._impl.close()

    def __enter__(self) -> SimRobot:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class ThreadSimRobot:
    """A simulated robot in a background thread; build errors are raised here, at once."""

    def __init__(
        self, world: WorldSpec, script: Script | None = None, *, frame_sink: FrameSink | None = None
    ) -> None:
        self._jobs: queue.Queue[tuple[Job, Future[Any]] | None] = queue.Queue()
        self._stop = threading.Event()
        self._sim: Sim | None = None
        self._closed = False
        ready: Future[HouseScene] = Future()
        self._thread = threading.Thread(
            target=self._run, args=(world, script, frame_sink, ready), name="sim", daemon=True
        )
        self._thread.start()
        self.house_scene = ready.result()  # re-raises a SimError from the worker

    def _run(
        self,
        world: WorldSpec,
        script: Script | None,
        frame_sink: FrameSink | None,
        ready: Future[HouseScene],
    ) -> None:
        from sim.engine import Sim  # pybullet loads only where the physics runs
        from sim.skills import SKILLS  # the table as it is now (a test may swap it)

        try:
            sim = Sim(world, script, skills=SKILLS, frame_sink=frame_sink)
        except BaseException as error:  # handed to the constructor, which re-raises it
            ready.set_exception(error)
            return
        self._sim = sim
        ready.set_result(sim.scene())
        try:
            while (item := self._jobs.get()) is not None:
                job, future = item
                if future.set_running_or_notify_cancel():
                    try:
                        future.set_result(job(sim))
                    except BaseException as error:
                        future.set_exception(error)
        finally:
            sim.close()

    def call(self, job: Job) -> Any:
        """Run a function on the Sim in the worker thread and return its result."""
        if self._closed:
            raise RuntimeError("the simulated robot is closed")
        future: Future[Any] = Future()
        self._jobs.put((job, future))
        return future.result()

    def execute(self, step: Step, timeout_s: float) -> SkillOutcome:
        if self._closed:
            return SkillOutcome(step, SkillStatus.REFUSED, "the simulated robot is closed")
        self._stop.clear()
        outcome: SkillOutcome = self.call(lambda sim: sim.execute(step, timeout_s, self._stop))
        return outcome

    def truth(self) -> Truth:
        result: Truth = self.call(lambda sim: sim.truth())
        return result

    def observe(self) -> tuple[Observation, ...]:
        sim = self._sim
        return () if sim is None else sim.observe()

    def stop(self) -> None:
        self._stop.set()

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        self._stop.set()
        self._jobs.put(None)
        self._thread.join(timeout=10)

    def __enter__(self) -> ThreadSimRobot:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
