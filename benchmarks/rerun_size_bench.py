"""Size of a rerun recording per simulated minute (issue 15: 12 minutes under 10 MB).

Drives the paper's scenarios (sim_bench.SCENARIOS) through the simulated robot into
one recording, a fresh house per scenario as after `/reset`, with the executive's
events and a person's and the robot's lines beside the frames, until ``--minutes`` of
sim time are recorded. Prints one JSON object: MB, simulated minutes, MB per simulated
minute and the size that rate gives for 12 minutes.

    python benchmarks/rerun_size_bench.py [--minutes 4] [--keep FILE.rrd]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from sim_bench import SCENARIOS  # noqa: E402

from chatbot.telemetry import ExecutiveRecorder, open_recorder  # noqa: E402
from kb.robot import Step  # noqa: E402
from kb.world import load_world  # noqa: E402
from sim.engine import Sim  # noqa: E402
from sim.script import load_script  # noqa: E402
from sim.skills import SKILLS  # noqa: E402

TARGET_MINUTES = 12
TARGET_MB = 10.0


class _Event:
    """An executive event as the listener reads it (to_json only)."""

    def __init__(self, data: dict[str, Any]) -> None:
        self.data = data

    def to_json(self) -> dict[str, Any]:
        return self.data


def _step_json(index: int, step: Step) -> dict[str, Any]:
    return {"index": index, "action": step.action, "args": list(step.args), "text": ""}


def record(path: Path, minutes: float) -> dict[str, Any]:
    """Record scenarios into ``path`` until ``minutes`` of sim time; return the figures."""
    recorder = open_recorder(f"save:{path}")
    assert recorder is not None
    listener = ExecutiveRecorder(recorder)
    simulated, sessions, frames = 0.0, 0, 0
    started = time.perf_counter()

    def count(frame: Any) -> None:
        nonlocal frames
        frames += 1
        recorder.log_frame(frame)

    try:
        while simulated < minutes * 60:
            for name, (events, steps) in SCENARIOS.items():
                world = load_world(None)
                sim = Sim(world, load_script(events, world), skills=SKILLS, frame_sink=count)
                sessions += 1
                try:
                    recorder.log_house(sim.scene())
                    recorder.log_person(f"scenario {name}, please")
                    plan = [_step_json(i, s) for i, s in enumerate(steps)]
                    listener(_Event({"event": "planned", "plan": plan}))
                    for index, step in enumerate(steps):
                        listener(_Event({"event": "step_started", "step": plan[index]}))
                        outcome = sim.execute(step, 120)
                        recorder.log_outcome(outcome)
                        listener(_Event({"event": "step_done", "step": plan[index]}))
                    listener(_Event({"event": "goal_reached", "reason": f"done: {name}"}))
                    recorder.log_robot(f"I finished {name}.")
                    simulated += sim.time
                finally:
                    sim.close()
                if simulated >= minutes * 60:
                    break
    finally:
        recorder.close()
    megabytes = path.stat().st_size / 1e6
    per_minute = megabytes / (simulated / 60)
    return {
        "benchmark": "rerun_size",
        "sessions": sessions,
        "frames": frames,
        "simulated_min": round(simulated / 60, 2),
        "mb": round(megabytes, 3),
        "mb_per_sim_min": round(per_minute, 3),
        "mb_for_12_min": round(per_minute * TARGET_MINUTES, 2),
        "target_mb_for_12_min": TARGET_MB,
        "wall_s": round(time.perf_counter() - started, 1),
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, default=4.0, help="sim minutes to record")
    parser.add_argument("--keep", type=Path, default=None, help="keep the recording here")
    args = parser.parse_args()
    saved = os.dup(1)
    os.dup2(2, 1)  # pybullet prints at C level; stdout carries only the JSON
    try:
        with tempfile.TemporaryDirectory() as folder:
            path = args.keep or Path(folder) / "bench.rrd"
            result = record(path, args.minutes)
    finally:
        os.dup2(saved, 1)
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
