"""The sim in a child process, behind the same Robot interface.

pybullet holds the GIL while it steps and renders, so a Sim in a thread stalls the
chat's event loop past 50 ms (benchmarks/sim_stall_bench.py measures it). In a child
process it cannot. The parent never imports pybullet: it sends commands down one pipe
and a reader thread takes what comes back up the other (observations as they are made,
scene frames, outcomes), so observe() works while a step is still running.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import os
import sys
import threading
import traceback
from collections import deque
from collections.abc import Iterator
from concurrent.futures import Future
from multiprocessing.connection import Connection
from typing import Any

from kb.robot import Observation, SkillOutcome, SkillStatus, Step
from kb.worldspec import WorldSpec
from sim.layout import SimError
from sim.scene import FrameSink, HouseScene, SceneFrame
from sim.script import Script
from sim.truth import Truth

SIM_NICENESS = 5
"""How much lower the child's CPU priority is than the parent's."""


def _child(
    world: WorldSpec,
    script: Script | None,
    send_frames: bool,
    commands: Connection,
    replies: Connection,
    stop: Any,
) -> None:
    """Run the Sim: build it, then execute commands until told to close."""
    os.dup2(2, 1)  # pybullet prints to C stdout; the parent's JSON owns stdout
    # On a busy machine the chat's event loop must win the CPU, not the physics.
    with contextlib.suppress(OSError):
        os.nice(SIM_NICENESS)
    from sim.engine import Sim  # imported here: only the child loads pybullet

    def send(kind: str, payload: object) -> None:
        replies.send((kind, payload))

    try:
        sim = Sim(
            world,
            script,
            frame_sink=(lambda f: send("frame", f)) if send_frames else None,
            observation_sink=lambda o: send("observation", o),
        )
    except Exception as error:  # the parent re-raises it from its constructor
        send("error", error)
        return
    send("ready", sim.scene())
    try:
        while True:
            message = commands.recv()
            if message[0] == "close":
                break
            if message[0] == "truth":
                send("truth", sim.truth())
                continue
            _, step, timeout_s = message
            try:
                send("outcome", sim.execute(step, timeout_s, stop))
            except Exception as error:
                send("outcome", SkillOutcome(step, SkillStatus.FAILED, f"the sim failed: {error}"))
    except EOFError:
        pass  # the parent went away
    finally:
        sim.close()
        send("closed", None)


@contextlib.contextmanager
def _real_stdio() -> Iterator[None]:
    """Give multiprocessing the process's real stdout and stderr while it spawns.

    A TUI (Textual) replaces sys.stderr with an object whose fileno() is not a real
    descriptor; multiprocessing's resource tracker passes that number to the child and
    the spawn fails with "bad value(s) in fds_to_keep".
    """
    saved = sys.stdout, sys.stderr
    if not _has_fd(sys.stdout) and sys.__stdout__ is not None:
        sys.stdout = sys.__stdout__
    if not _has_fd(sys.stderr) and sys.__stderr__ is not None:
        sys.stderr = sys.__stderr__
    try:
        yield
    finally:
        sys.stdout, sys.stderr = saved


def _has_fd(stream: Any) -> bool:
    try:
        return int(stream.fileno()) >= 0
    except (AttributeError, OSError, ValueError):
        return False


class SimProcessRobot:
    """A simulated robot whose physics runs in a child process."""

    def __init__(
        self, world: WorldSpec, script: Script | None = None, *, frame_sink: FrameSink | None = None
    ) -> None:
        context = mp.get_context("spawn")  # fork would copy the parent's threads' locks
        commands_in, self._commands_out = context.Pipe(duplex=False)  # (reader, writer)
        self._replies, replies_out = context.Pipe(duplex=False)
        with _real_stdio():  # creating the Event starts multiprocessing's resource tracker
            self._stop = context.Event()
        self._frame_sink = frame_sink
        self._observations: deque[Observation] = deque()
        self._pending: Future[SkillOutcome] | None = None
        self._truth: Future[Truth] | None = None
        self._lock = threading.Lock()
        self._closed = False
        self._process = context.Process(
            target=_child,
            name="semplan-sim",
            daemon=True,
            args=(world, script, frame_sink is not None, commands_in, replies_out, self._stop),
        )
        with _real_stdio():
            self._process.start()
        commands_in.close()
        replies_out.close()  # so recv() sees EOF when the child dies
        kind, payload = self._receive_start()
        if kind == "error":
            self._process.join(timeout=5)
            raise payload
        self.house_scene: HouseScene = payload
        self._reader = threading.Thread(target=self._read, name="sim-reader", daemon=True)
        self._reader.start()

    def _receive_start(self) -> tuple[str, Any]:
        while True:
            try:
                if not self._replies.poll(60):
                    raise SimError("the simulator process did not start within 60 s")
                kind, payload = self._replies.recv()
            except EOFError:
                raise SimError(
                    "the simulator process ended before the house was built "
                    "(its error is on stderr)"
                ) from None
            if kind in ("ready", "error"):
                return kind, payload
            if kind == "frame" and self._frame_sink is not None:
                self._deliver(payload)
            elif kind == "observation":
                self._observations.append(payload)

    def _read(self) -> None:
        while True:
            try:
                kind, payload = self._replies.recv()
            except (EOFError, OSError):
                break
            if kind == "observation":
                self._observations.append(payload)
            elif kind == "frame" and self._frame_sink is not None:
                self._deliver(payload)
            elif kind == "outcome" and self._pending is not None:
                self._pending.set_result(payload)
            elif kind == "truth" and self._truth is not None:
                self._truth.set_result(payload)
            elif kind == "closed":
                break
        for pending in (self._pending, self._truth):
            if pending is not None and not pending.done():
                pending.set_exception(RuntimeError("the sim process ended"))

    def _deliver(self, frame: SceneFrame) -> None:
        """Hand a frame to the sink; a sink that fails is dropped, the robot goes on."""
        assert self._frame_sink is not None
        try:
            self._frame_sink(frame)
        except Exception:
            traceback.print_exc(file=sys.stderr)
            print("semplan sim: the frame sink failed; no more frames", file=sys.stderr)
            self._frame_sink = None

    def execute(self, step: Step, timeout_s: float) -> SkillOutcome:
        with self._lock:  # one step at a time, like the thread host
            if self._closed or not self._process.is_alive():
                return SkillOutcome(step, SkillStatus.REFUSED, "the simulated robot is closed")
            self._stop.clear()
            self._pending = Future()
            self._commands_out.send(("execute", step, timeout_s))
            try:
                return self._pending.result()
            except RuntimeError as error:
                return SkillOutcome(step, SkillStatus.FAILED, str(error))

    def truth(self) -> Truth:
        """Return what is really where; waits for a running step to end first."""
        with self._lock:
            if self._closed or not self._process.is_alive():
                raise RuntimeError("the simulated robot is closed")
            self._truth = Future()
            self._commands_out.send(("truth",))
            return self._truth.result(timeout=30)

    def observe(self) -> tuple[Observation, ...]:
        out = []
        while self._observations:
            out.append(self._observations.popleft())
        return tuple(out)

    def stop(self) -> None:
        self._stop.set()

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        self._stop.set()
        with contextlib.suppress(BrokenPipeError, OSError):
            self._commands_out.send(("close",))
        self._reader.join(timeout=10)
        self._process.join(timeout=10)
        if self._process.is_alive():
            self._process.terminate()

    def __enter__(self) -> SimProcessRobot:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
