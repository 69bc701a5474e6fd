"""The sim in a child process, behind the same Robot interface.

pybullet holds the GIL while it steps and renders, so a Sim in a thread stalls the
chat's event loop past 50 ms (benchmarks/sim_stall_bench.py measures it). In a child
process it cannot. The parent never imports pybullet: it sends commands down one pipe
and a reader thread takes what comes back up the other (observations as they are made,
scene frames, outcomes), so observe() works while a step is still running.

A child that dies, stops whole or hangs must not hold the task for the executive's
whole step limit (65 s by default). A thread in the child sends a heartbeat with the
sim's progress (steps begun, sim clock) every BEAT_S; while the parent waits for a
reply it gives the child up, kills it and answers LOST when the child's process ended,
when no sign of life came for ``Watchdog.silence_s``, or when the sim clock stood
still for ``Watchdog.stall_s`` during a step. The sim runs faster than real time and
every skill ticks the clock, so a few seconds without a tick mean a hang, not a
slow skill. After that every step is LOST at once: nothing is retried against a dead
child.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import os
import signal
import sys
import threading
import time
import traceback
from collections import deque
from collections.abc import Callable
from concurrent.futures import Future
from concurrent.futures import TimeoutError as FutureTimeout
from dataclasses import dataclass
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any, TypeVar

from kb.robot import Observation, SkillOutcome, SkillStatus, Step
from kb.spawning import real_stdio, send_output_to
from kb.worldspec import WorldSpec
from sim.layout import SimError
from sim.scene import FrameSink, HouseScene, SceneFrame
from sim.script import Do, Script
from sim.truth import Truth

SIM_NICENESS = 5
"""How much lower the child's CPU priority is than the parent's."""
BEAT_S = 0.2
"""Wall seconds between the child's heartbeats."""
POLL_S = 0.05
"""How often the parent checks the heartbeat while it waits for a reply."""
STOPPED = "the simulator stopped"

T = TypeVar("T")


@dataclass(frozen=True)
class Watchdog:
    """How long a child may be silent, or its clock stand still in a step, before it
    is given up for lost."""

    silence_s: float = 3.0
    stall_s: float = 4.0

    def __post_init__(self) -> None:
        if self.silence_s <= BEAT_S or self.stall_s <= 0:
            raise ValueError(f"the watchdog's limits must be longer than a beat ({BEAT_S} s)")


class _Heart:
    """The child's heartbeat: a thread that sends the sim's progress until stopped."""

    def __init__(self, sim: Any, send: Callable[[str, object], None]) -> None:
        self._sim = sim
        self._send = send
        self._done = threading.Event()
        self._thread = threading.Thread(target=self._beat, name="sim-heart", daemon=True)
        self._thread.start()

    def _beat(self) -> None:
        while not self._done.wait(BEAT_S):
            try:
                self._send("beat", (self._sim.steps, self._sim.time))
            except (BrokenPipeError, OSError):
                return  # the parent went away

    def stop(self) -> None:
        self._done.set()


def _play_fault(fault: Do) -> None:
    """Do to this process what a scripted simulator fault says."""
    if fault is Do.KILL_SIM:
        os.kill(os.getpid(), signal.SIGKILL)
    elif fault is Do.FREEZE_SIM:
        os.kill(os.getpid(), signal.SIGSTOP)
    elif fault is Do.HANG_SIM:
        threading.Event().wait()  # never set: the physics loop never comes back


def _child(
    world: WorldSpec,
    script: Script | None,
    send_frames: bool,
    commands: Connection,
    replies: Connection,
    stop: Any,
    output: Path | None = None,
) -> None:
    """Run the Sim: build it, then execute commands until told to close."""
    send_output_to(output)
    # On a busy machine the chat's event loop must win the CPU, not the physics.
    with contextlib.suppress(OSError):
        os.nice(SIM_NICENESS)
    from sim.engine import Sim  # imported here: only the child loads pybullet
    from sim.skills import SKILLS

    sending = threading.Lock()  # the heartbeat thread sends too

    def send(kind: str, payload: object) -> None:
        with sending:
            replies.send((kind, payload))

    try:
        sim = Sim(
            world,
            script,
            skills=SKILLS,
            frame_sink=(lambda f: send("frame", f)) if send_frames else None,
            observation_sink=lambda o: send("observation", o),
        )
    except Exception as error:  # the parent re-raises it from its constructor
        send("error", error)
        return
    send("ready", sim.scene())
    heart = _Heart(sim, send)
    steps = 0
    try:
        while True:
            message = commands.recv()
            if message[0] == "close":
                break
            if message[0] == "truth":
                send("truth", sim.truth())
                continue
            _, step, timeout_s = message
            steps += 1
            fault = script.sim_fault_at(steps) if script is not None else None
            if fault is not None:
                _play_fault(fault)
            try:
                send("outcome", sim.execute(step, timeout_s, stop))
            except Exception as error:
                send("outcome", SkillOutcome(step, SkillStatus.FAILED, f"the sim failed: {error}"))
    except EOFError:
        pass  # the parent went away
    finally:
        heart.stop()
        sim.close()
        with contextlib.suppress(BrokenPipeError, OSError):
            send("closed", None)


class _Lost(Exception):
    """The child was given up; ``reason`` says why, for a person."""

    def __init__(self, reason: str) -> None:
        super().__init__(reason)
        self.reason = reason


class SimProcessRobot:
    """A simulated robot whose physics runs in a child process."""

    def __init__(
        self,
        world: WorldSpec,
        script: Script | None = None,
        *,
        frame_sink: FrameSink | None = None,
        watchdog: Watchdog | None = None,
        output: Path | None = None,
    ) -> None:
        """``output``: the file the child's own prints go to (None: this process's stderr)."""
        self._output = output
        self._watchdog = watchdog or Watchdog()
        self._lost: str | None = None
        """Why the child was given up (None while it lives)."""
        self._alive_at = time.monotonic()
        self._progress: tuple[int, float] = (0, 0.0)
        context = mp.get_context("spawn")  # fork would copy the parent's threads' locks
        commands_in, self._commands_out = context.Pipe(duplex=False)  # (reader, writer)
        self._replies, replies_out = context.Pipe(duplex=False)
        with real_stdio():  # creating the Event starts multiprocessing's resource tracker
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
            args=(
                world,
                script,
                frame_sink is not None,
                commands_in,
                replies_out,
                self._stop,
                output,
            ),
        )
        with real_stdio():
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
                where = "on stderr" if self._output is None else f"in {self._output}"
                raise SimError(
                    f"the simulator process ended before the house was built (its error is {where})"
                ) from None
            self._alive_at = time.monotonic()  # building the house may take seconds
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
            self._alive_at = time.monotonic()
            if kind == "beat":
                self._progress = payload
            elif kind == "observation":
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
            if self._closed and self._lost is None:
                return SkillOutcome(step, SkillStatus.REFUSED, "the simulated robot is closed")
            if self._lost is None and not self._process.is_alive():
                self._lose("its process ended")
            if self._lost is not None:
                return SkillOutcome(step, SkillStatus.LOST, self._lost)
            self._stop.clear()
            pending: Future[SkillOutcome] = Future()
            self._pending = pending
            try:
                self._send(("execute", step, timeout_s))
                return self._wait(pending, in_step=True)
            except _Lost as lost:
                return SkillOutcome(step, SkillStatus.LOST, lost.reason)

    def truth(self) -> Truth:
        """Return what is really where; waits for a running step to end first."""
        with self._lock:
            if self._lost is not None:
                raise RuntimeError(self._lost)
            if self._closed or not self._process.is_alive():
                raise RuntimeError("the simulated robot is closed")
            truth: Future[Truth] = Future()
            self._truth = truth
            try:
                self._send(("truth",))
                return self._wait(truth, in_step=False)
            except _Lost as lost:
                raise RuntimeError(lost.reason) from None

    def _send(self, command: tuple[Any, ...]) -> None:
        try:
            self._commands_out.send(command)
        except (BrokenPipeError, OSError):  # it died since the last look
            raise _Lost(self._lose("its process ended")) from None

    def _wait(self, reply: Future[T], *, in_step: bool) -> T:
        """Return the child's reply; raise _Lost (having killed the child) if it dies,
        falls silent, or, in a step, its clock stands still too long."""
        progress, moved_at = self._progress, time.monotonic()
        while True:
            try:
                return reply.result(timeout=POLL_S)
            except FutureTimeout:
                pass
            except RuntimeError:  # the reader saw the pipe close: the child is gone
                raise _Lost(self._lose("its process ended")) from None
            now = time.monotonic()
            if self._progress != progress:
                progress, moved_at = self._progress, now
            limits = self._watchdog
            why = None
            if not self._process.is_alive() and not reply.done():
                why = "its process ended"
            elif now - self._alive_at > limits.silence_s:
                why = f"it gave no sign of life for {limits.silence_s:g} s"
            elif in_step and now - moved_at > limits.stall_s:
                why = f"its clock stood still for {limits.stall_s:g} s"
            if why is not None:
                raise _Lost(self._lose(why))

    def _lose(self, why: str) -> str:
        """Give the child up: kill it (a stopped process too) and remember why."""
        if self._lost is None:
            self._lost = f"{STOPPED} ({why})"
            with contextlib.suppress(OSError, ValueError):
                self._process.kill()
                self._process.join(timeout=5)
        return self._lost

    @property
    def lost(self) -> str | None:
        """Return why the simulator was given up, or None while it runs."""
        return self._lost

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
        if self._lost is None:
            with contextlib.suppress(BrokenPipeError, OSError):
                self._commands_out.send(("close",))
            self._process.join(timeout=10)
        if self._process.is_alive():
            self._process.kill()  # a stopped (frozen) child ignores a polite SIGTERM
            self._process.join(timeout=5)
        self._reader.join(timeout=10)

    def __enter__(self) -> SimProcessRobot:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
