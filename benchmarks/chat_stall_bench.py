"""How long does the real chat's event loop stall while the real robot does a task?

The chat app (chatbot.app over chatbot.backend.SimBackend: stanza, dialogue, clingo,
executive, pybullet in its child process, rerun recording) runs headless under
App.run_test with a temporary KB. A 5 ms timer in the app measures how late each tick
fires, first while the robot is idle, then while it does "bring me a coke from the
cupboard" in the default house, typed into the chat as a person would. The target is
a worst stall under 50 ms while the robot works. Prints JSON.

    python benchmarks/chat_stall_bench.py [--models DIR] [--rerun save|off] [--idle-seconds 3]
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from textual.widgets import Input  # noqa: E402

from chatbot.app import SemplanApp, make_app  # noqa: E402
from chatbot.backend import GREETING, SimBackend  # noqa: E402
from chatbot.session import (  # noqa: E402
    BackendError,
    Emit,
    RerunMode,
    RerunTarget,
    SessionEvent,
    TaskEnded,
)

TICK_S = 0.005
TARGET_STALL_MS = 50.0
SIZE = (120, 40)
COMMAND = "bring me a coke from the cupboard"
BOOT_TIMEOUT_S = 300.0
TASK_TIMEOUT_S = 600.0
STALL_NOTE_S = 0.02
WORST_KEPT = 5


class WatchedBackend:
    """A SimBackend whose events are also seen here: boot done, task ended, counts."""

    def __init__(self, inner: SimBackend) -> None:
        self.inner = inner
        self.booted = threading.Event()
        self.task_ended = threading.Event()
        self.outcome: dict[str, Any] = {}
        self.errors: list[str] = []
        self.counts: dict[str, int] = {}
        self.timeline: list[tuple[float, str]] = []
        """(perf_counter, event name) of every event, to say what came before a stall."""

    def start(self, emit: Emit) -> None:
        def watching(event: SessionEvent) -> None:
            name = type(event).__name__
            self.counts[name] = self.counts.get(name, 0) + 1
            self.timeline.append((time.perf_counter(), name))
            if getattr(event, "text", None) == GREETING:
                self.booted.set()
            if isinstance(event, BackendError):
                self.errors.append(event.text)
            if isinstance(event, TaskEnded):
                self.outcome = {"success": event.success, "text": event.text}
                self.task_ended.set()
            emit(event)

        self.inner.start(watching)

    def submit(self, text: str) -> None:
        self.inner.submit(text)

    def stop_task(self) -> None:
        self.inner.stop_task()

    def explain(self) -> None:
        self.inner.explain()

    def save_transcript(self, path: Path) -> None:
        self.inner.save_transcript(path)

    def reset(self) -> None:
        self.inner.reset()

    def load_world(self, path: Path) -> None:
        self.inner.load_world(path)

    def shutdown(self, timeout_s: float) -> None:
        self.inner.shutdown(timeout_s)


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))] if ordered else 0.0


def figures(lags_s: list[float]) -> dict[str, float | int]:
    ms = [v * 1000 for v in lags_s] or [0.0]
    return {
        "worst_ms": round(max(ms), 2),
        "p99_ms": round(percentile(ms, 0.99), 2),
        "p50_ms": round(statistics.median(ms), 2),
        "ticks": len(lags_s),
    }


class LagMeter:
    """A 5 ms timer in the app; each tick's lateness goes to the current phase's list."""

    def __init__(self) -> None:
        self.phases: dict[str, list[float]] = {}
        self.late: dict[str, list[tuple[float, float]]] = {}
        """Per phase, (when the late tick fired, lag) for ticks later than STALL_NOTE_S."""
        self.phase: str | None = None
        self.began: dict[str, float] = {}
        self._last = time.perf_counter()

    def tick(self) -> None:
        now = time.perf_counter()
        if self.phase is not None:
            lag = max(0.0, now - self._last - TICK_S)
            self.phases.setdefault(self.phase, []).append(lag)
            if lag > STALL_NOTE_S:
                self.late.setdefault(self.phase, []).append((now, lag))
        self._last = now

    def begin(self, phase: str) -> None:
        self.phase, self._last = phase, time.perf_counter()
        self.began[phase] = self._last

    def worst(self, phase: str, timeline: list[tuple[float, str]]) -> list[dict[str, Any]]:
        """Return the phase's worst stalls: when (s into the phase), how long, after what."""
        start = self.began.get(phase, 0.0)
        rows = []
        for at, lag in sorted(self.late.get(phase, []), key=lambda r: -r[1])[:WORST_KEPT]:
            before = [name for t, name in timeline if t <= at - lag]
            rows.append(
                {
                    "at_s": round(at - lag - start, 3),
                    "ms": round(lag * 1000, 1),
                    "after_event": before[-1] if before else None,
                }
            )
        return rows


async def wait_for(flag: threading.Event, timeout_s: float, what: str) -> float:
    """Wait (without blocking the loop) until ``flag`` is set; return the seconds taken."""
    start = time.perf_counter()
    while not flag.is_set():
        if time.perf_counter() - start > timeout_s:
            raise TimeoutError(f"{what} took longer than {timeout_s:.0f} s")
        await asyncio.sleep(0.02)
    return time.perf_counter() - start


async def measure(app: SemplanApp, backend: WatchedBackend, idle_s: float) -> dict[str, Any]:
    meter = LagMeter()
    async with app.run_test(size=SIZE) as pilot:
        app.set_interval(TICK_S, meter.tick)
        meter.begin("boot")
        boot_s = await wait_for(backend.booted, BOOT_TIMEOUT_S, "starting the robot")
        await pilot.pause(0.5)
        meter.begin("idle")
        await asyncio.sleep(idle_s)
        field = app.query_one("#input", Input)
        field.value = COMMAND
        meter.begin("task")
        await pilot.press("enter")
        task_s = await wait_for(backend.task_ended, TASK_TIMEOUT_S, "the task")
        meter.begin("after")
        await pilot.pause(0.5)
        meter.phase = None
        await app.action_quit()
    return {
        "boot_s": round(boot_s, 2),
        "boot": figures(meter.phases.get("boot", [])),
        "idle": figures(meter.phases.get("idle", [])),
        "task": {
            **figures(meter.phases.get("task", [])),
            "task_s": round(task_s, 2),
            "worst_stalls": meter.worst("task", backend.timeline),
            "events_s": [
                [round(t - meter.began["task"], 3), name]
                for t, name in backend.timeline
                if t >= meter.began["task"]
            ],
        },
        "outcome": backend.outcome,
        "errors": backend.errors,
        "events": backend.counts,
    }


def run(models: Path | None, rerun: str, idle_s: float) -> dict[str, Any]:
    with tempfile.TemporaryDirectory(prefix="semplan-chat-bench-") as folder:
        home = Path(folder)
        for variable in ("XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME"):
            (home / variable.lower()).mkdir()
            os.environ[variable] = str(home / variable.lower())  # rerun's config stays here
        target = (
            RerunTarget(RerunMode.SAVE, home / "session.rrd")
            if rerun == "save"
            else RerunTarget(RerunMode.OFF)
        )
        backend = WatchedBackend(
            SimBackend(world_path=None, kb_path=home / "kb.sqlite", rerun=target, models=models)
        )
        result = asyncio.run(measure(make_app(backend), backend, idle_s))
        if target.path is not None and target.path.exists():
            result["recording_mb"] = round(target.path.stat().st_size / 1e6, 2)
    return result


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--models", type=Path, default=None, help="stanza models folder")
    parser.add_argument("--rerun", choices=("save", "off"), default="save")
    parser.add_argument("--idle-seconds", type=float, default=3.0)
    args = parser.parse_args()
    saved = os.dup(1)
    os.dup2(2, 1)  # pybullet and stanza print at C level; stdout carries only the JSON
    try:
        result = run(args.models, args.rerun, args.idle_seconds)
    except TimeoutError as error:
        os.dup2(saved, 1)
        print(json.dumps({"benchmark": "chat_stall", "error": str(error)}))
        return 1
    finally:
        os.dup2(saved, 1)
    task = result["task"]
    print(
        json.dumps(
            {
                "benchmark": "chat_stall",
                "command": COMMAND,
                "rerun": args.rerun,
                "cpus": os.cpu_count(),
                "load_average": round(os.getloadavg()[0], 2),
                "tick_ms": TICK_S * 1000,
                "target_stall_ms": TARGET_STALL_MS,
                "met": task["worst_ms"] < TARGET_STALL_MS,
                **result,
            }
        )
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
