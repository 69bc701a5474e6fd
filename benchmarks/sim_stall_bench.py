"""How long does an asyncio loop stall while the simulated robot works beside it?

The chat's event loop must stay responsive (< 50 ms) while the robot runs a task. An
asyncio loop ticks every 5 ms; the executive (a plain thread, as in the app) drives a
scenario-sized task through the robot; each tick's lateness is a stall. Prints JSON:
worst and p99 stall in ms, per robot host (thread, process).

    python benchmarks/sim_stall_bench.py [--host thread|process|both] [--runs N] [--world FILE]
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
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from sim_bench import SCENARIOS  # benchmarks/ is the script's folder

from kb.robot import Robot  # noqa: E402
from kb.world import load_world  # noqa: E402

TICK_S = 0.005
TASK = SCENARIOS["1_vague_coke"][1]  # paper scenario 1 as the planner would ground it


def make_robot(host: str, world_path: str | None) -> Robot:
    from sim.robot import SimRobot

    return SimRobot(load_world(world_path), host=host)


async def measure(robot: Robot) -> dict[str, Any]:
    """Return stall figures while the task runs in an executive thread."""
    done = threading.Event()
    outcomes: list[str] = []

    def executive() -> None:
        try:
            for step in TASK:
                outcomes.append(robot.execute(step, timeout_s=120).status.value)
                robot.observe()
        finally:
            done.set()

    worker = threading.Thread(target=executive, name="executive")
    stalls: list[float] = []
    started = time.perf_counter()
    worker.start()
    expected = time.perf_counter()
    while not done.is_set():
        expected += TICK_S
        await asyncio.sleep(max(0.0, expected - time.perf_counter()))
        late = time.perf_counter() - expected
        stalls.append(max(0.0, late))
        expected = max(expected, time.perf_counter())
    worker.join()
    stalls.sort()
    return {
        "worst_stall_ms": round(stalls[-1] * 1000, 2),
        "p99_stall_ms": round(stalls[int(0.99 * (len(stalls) - 1))] * 1000, 2),
        "median_stall_ms": round(statistics.median(stalls) * 1000, 2),
        "ticks": len(stalls),
        "task_wall_s": round(time.perf_counter() - started, 2),
        "outcomes": outcomes,
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--host", choices=("thread", "process", "both"), default="both")
    parser.add_argument("--world", default=None)
    parser.add_argument("--runs", type=int, default=3, help="runs per host (worst is kept)")
    args = parser.parse_args()
    hosts = ("thread", "process") if args.host == "both" else (args.host,)
    results = {}
    saved = os.dup(1)
    os.dup2(2, 1)  # pybullet prints at C level; stdout carries only the JSON
    try:
        for host in hosts:
            runs = []
            for _ in range(args.runs):
                robot = make_robot(host, args.world)
                try:
                    runs.append(asyncio.run(measure(robot)))
                finally:
                    robot.close()
            results[host] = {
                "worst_stall_ms": max(r["worst_stall_ms"] for r in runs),
                "p99_stall_ms": max(r["p99_stall_ms"] for r in runs),
                "runs": runs,
            }
    finally:
        os.dup2(saved, 1)
    print(
        json.dumps(
            {
                "benchmark": "sim_stall",
                "tick_ms": TICK_S * 1000,
                "cpus": os.cpu_count(),
                "hosts": results,
            }
        )
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
