"""How long does the chat's event loop stall while a backend thread works and reports?

The chat app runs headless (App.run_test) beside a backend thread that does
GIL-holding work in chunks, as pybullet does when it steps or renders, and emits
SessionEvents at a high rate through the real bridge. A timer in the app measures how
late each 5 ms tick fires (the event loop's stall), and keys posted as the terminal
driver posts them are timed until the input shows them. A run without the backend is
the baseline; loaded runs vary the worker's duty cycle. Target: worst stall < 50 ms.
Prints JSON.

    python benchmarks/tui_stall_bench.py [--seconds 5] [--rate 2000] [--chunk-ms 5]
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import statistics
import sys
import threading
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from textual import events  # noqa: E402
from textual.widgets import Input  # noqa: E402

from chatbot.app import SemplanApp, make_app  # noqa: E402
from chatbot.session import (  # noqa: E402
    Emit,
    KnowledgeShown,
    PlanShown,
    RobotSaid,
    RobotStatus,
    StepState,
    StepStateChanged,
    StepView,
)

TICK_S = 0.005
TARGET_STALL_MS = 50.0
SIZE = (120, 40)
PLAN = tuple(StepView(i, f"step {i}: move to the place number {i}") for i in range(12))
BELIEFS = tuple(f"object{i} is on the table{i % 7}" for i in range(60))
ASSUMPTIONS = tuple(f"a thing{i} is in the cupboard" for i in range(10))


def gil_chunk(n: int) -> int:
    # sum over a range runs in C without giving up the GIL, like one long pybullet call.
    return sum(range(n))


def calibrate(chunk_ms: float) -> int:
    """Return the range size whose sum takes about ``chunk_ms`` on this machine."""
    n = 10_000
    while True:
        start = time.perf_counter()
        gil_chunk(n)
        took_ms = (time.perf_counter() - start) * 1000
        if took_ms >= 1.0:
            return max(1, int(n * chunk_ms / took_ms))
        n *= 2


class LoadBackend:
    """A ChatBackend whose worker alternates GIL-holding chunks with bursts of events.

    ``duty`` is the share of the worker's time spent in chunks; it sleeps the rest, as
    a simulator stepping in real time does (1.0: it never rests).
    """

    def __init__(self, seconds: float, rate_hz: float, chunk_n: int, duty: float) -> None:
        if not 0.0 < duty <= 1.0:
            raise ValueError(f"duty must be in (0, 1], got {duty}")
        self.seconds, self.rate_hz, self.chunk_n, self.duty = seconds, rate_hz, chunk_n, duty
        self.emitted = 0
        self.finished = threading.Event()
        self._stop = threading.Event()

    def start(self, emit: Emit) -> None:
        threading.Thread(target=self._work, args=(emit,), daemon=True).start()

    def _work(self, emit: Emit) -> None:
        start = time.perf_counter()
        emit(PlanShown(PLAN))
        while not self._stop.is_set() and time.perf_counter() - start < self.seconds:
            chunk_start = time.perf_counter()
            gil_chunk(self.chunk_n)
            if self.duty < 1.0:
                took = time.perf_counter() - chunk_start
                time.sleep(took * (1.0 - self.duty) / self.duty)
            due = int((time.perf_counter() - start) * self.rate_hz)
            while self.emitted < due:
                emit(self._event(self.emitted))
                self.emitted += 1
        self.finished.set()

    def _event(self, n: int) -> RobotStatus | StepStateChanged | RobotSaid | KnowledgeShown:
        if n % 500 == 0:
            return KnowledgeShown(BELIEFS, ASSUMPTIONS)
        if n % 50 == 0:
            return RobotSaid(f"report number {n}: all is well")
        if n % 5 == 0:
            index = (n // 5) % len(PLAN)
            return StepStateChanged(index, StepState.RUNNING if n % 2 else StepState.DONE)
        return RobotStatus("kitchen", ("coke1",), f"step {n % len(PLAN)}")

    def submit(self, text: str) -> None: ...
    def stop_task(self) -> None: ...
    def explain(self) -> None: ...
    def save_transcript(self, path: Path) -> None: ...
    def reset(self) -> None: ...
    def load_world(self, path: Path) -> None: ...

    def shutdown(self, timeout_s: float) -> None:
        self._stop.set()


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))] if ordered else 0.0


def figures(values_s: list[float]) -> dict[str, float]:
    ms = [v * 1000 for v in values_s] or [0.0]
    return {
        "max": round(max(ms), 2),
        "p99": round(percentile(ms, 0.99), 2),
        "p50": round(statistics.median(ms), 2),
    }


async def time_keypress(app: SemplanApp, field: Input) -> float:
    """Return the seconds from a key arriving (as from the terminal) to the input showing it."""
    before = len(field.value)
    key = events.Key("a", "a")
    key.set_sender(app)
    start = time.perf_counter()
    app.post_message(key)  # what the driver does for a real key
    while len(field.value) == before:
        await asyncio.sleep(0.001)
    return time.perf_counter() - start


async def measure(
    app: SemplanApp, seconds: float, done: threading.Event | None
) -> dict[str, object]:
    """Return tick lateness and keypress latency while the app runs for ``seconds``."""
    stalls: list[float] = []
    keys: list[float] = []
    async with app.run_test(size=SIZE) as pilot:
        await pilot.pause(0.2)  # let the first screen settle before measuring
        field = app.query_one("#input", Input)
        last = time.perf_counter()

        def tick() -> None:
            nonlocal last
            now = time.perf_counter()
            stalls.append(max(0.0, now - last - TICK_S))
            last = now

        app.set_interval(TICK_S, tick)
        end = time.perf_counter() + seconds
        cpu_start, wall_start = time.thread_time(), time.perf_counter()
        while time.perf_counter() < end and not (done is not None and done.is_set()):
            keys.append(await time_keypress(app, field))
            await asyncio.sleep(0.05)
        ui_cpu = (time.thread_time() - cpu_start) / (time.perf_counter() - wall_start)
    return {
        "stall_ms": figures(stalls[1:]),
        "keypress_ms": figures(keys),
        "keys": len(keys),
        "ui_thread_cpu_share": round(ui_cpu, 3),
    }


SCENARIOS = (0.25, 0.5, 1.0)
"""Worker duty cycles measured: a sim stepping in real time, a busy one, one never resting."""


async def run(seconds: float, rate_hz: float, chunk_ms: float) -> dict[str, object]:
    chunk_n = calibrate(chunk_ms)
    idle = LoadBackend(0.0, 0.0, 1, 1.0)
    baseline = await measure(make_app(idle), min(seconds, 2.0), None)
    loaded: dict[str, object] = {}
    for duty in SCENARIOS:
        load = LoadBackend(seconds, rate_hz, chunk_n, duty)
        result = await measure(make_app(load), seconds + 1.0, load.finished)
        loaded[f"duty_{duty}"] = {**result, "events_emitted": load.emitted}
    return {
        "benchmark": "tui_stall",
        "python": sys.version.split()[0],
        "cpus": os.cpu_count(),
        "load_average": os.getloadavg()[0],
        "seconds": seconds,
        "event_rate_hz": rate_hz,
        "gil_chunk_ms": chunk_ms,
        "tick_ms": TICK_S * 1000,
        "target_stall_ms": TARGET_STALL_MS,
        "baseline": baseline,
        "under_load": loaded,
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=5.0, help="how long the backend works")
    parser.add_argument("--rate", type=float, default=2000.0, help="events per second")
    parser.add_argument(
        "--chunk-ms", type=float, default=5.0, help="length of one GIL-holding chunk of work"
    )
    args = parser.parse_args()
    print(json.dumps(asyncio.run(run(args.seconds, args.rate, args.chunk_ms))))
    return 0


if __name__ == "__main__":
    sys.exit(main())
