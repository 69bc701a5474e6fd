"""Speed of the simulated robot: look latency, real-time factor, paper-scenario tasks.

Targets (issue 4): a look (render + detection) < 50 ms; the sim faster than real time;
a paper-scenario task < 30 s of wall time headless. Prints one JSON document.

    python benchmarks/sim_bench.py [--world FILE] [--looks N]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from kb.robot import Step  # noqa: E402
from kb.world import load_world  # noqa: E402
from sim.engine import Sim  # noqa: E402
from sim.robot import SimRobot  # noqa: E402
from sim.script import load_script  # noqa: E402
from sim.skills import SKILLS  # noqa: E402

# The paper's scenarios as the planner would ground them in the default house, with the
# scripted changes that make them happen (section VII).
SCENARIOS: dict[str, tuple[list[dict[str, object]], tuple[Step, ...]]] = {
    "1_vague_coke": (
        [],
        (
            Step("moveIn", ("kitchen", "study", "door_study_kitchen")),
            Step("moveTo", ("kitchen_table", "kitchen")),
            Step("findObj", ("coke1", "kitchen_table")),
            Step("moveTo", ("cupboard", "kitchen")),
            Step("findObj", ("coke1", "cupboard")),
            Step("pickup", ("coke1", "cupboard", "hand")),
            Step("moveIn", ("study", "kitchen", "door_study_kitchen")),
            Step("moveTo", ("jamie", "study")),
            Step("give", ("coke1", "jamie", "hand")),
        ),
    ),
    "3_disappearing_coke": (
        [
            {"when": {"arrive": "cupboard"}, "do": "move", "object": "coke1", "to": "dining_table"},
            {"when": {"arrive": "cupboard"}, "do": "move", "object": "coke2", "to": "dining_table"},
        ],
        (
            Step("moveIn", ("kitchen", "study", "door_study_kitchen")),
            Step("moveTo", ("cupboard", "kitchen")),
            Step("findObj", ("coke1", "cupboard")),
            Step("moveTo", ("kitchen_table", "kitchen")),
            Step("findObj", ("coke1", "kitchen_table")),
            Step("moveIn", ("dining_room", "kitchen", "door_kitchen_dining")),
            Step("moveTo", ("dining_table", "dining_room")),
            Step("findObj", ("coke1", "dining_table")),
            Step("pickup", ("coke1", "dining_table", "hand")),
            Step("moveIn", ("kitchen", "dining_room", "door_kitchen_dining")),
            Step("moveIn", ("study", "kitchen", "door_study_kitchen")),
            Step("moveTo", ("jamie", "study")),
            Step("give", ("coke1", "jamie", "hand")),
        ),
    ),
    "5_failed_grasp": (
        [{"do": "fail_grasp", "object": "bowl1", "times": 2}],
        (
            Step("moveIn", ("kitchen", "study", "door_study_kitchen")),
            Step("moveTo", ("kitchen_table", "kitchen")),
            Step("findObj", ("bowl1", "kitchen_table")),
            Step("pickup", ("bowl1", "kitchen_table", "hand")),
            Step("pickup", ("bowl1", "kitchen_table", "hand")),
            Step("moveIn", ("study", "kitchen", "door_study_kitchen")),
            Step("moveTo", ("jamie", "study")),
        ),
    ),
}


def look_latency(world_path: str | None, looks: int) -> dict[str, dict[str, float]]:
    """Return ms per findObj (one to three renders) and per single render + detection."""
    world = load_world(world_path)
    sim = Sim(world, skills=SKILLS)
    try:
        sim.execute(Step("moveIn", ("kitchen", "study", "door_study_kitchen")), 60)
        sim.execute(Step("moveTo", ("kitchen_table", "kitchen")), 60)
        times, renders = [], []
        table = world.furniture_by_id("kitchen_table")
        assert table is not None
        target = (table.at[0], table.at[1], table.size[2])
        for _ in range(looks):
            started = time.perf_counter()
            sim.execute(Step("findObj", ("cup1", "kitchen_table")), 60)
            times.append((time.perf_counter() - started) * 1000)
            started = time.perf_counter()
            sim.camera.look(sim.body.point_head(target), target, sim.room, "kitchen_table")
            renders.append((time.perf_counter() - started) * 1000)
    finally:
        sim.close()
    return {"find_obj": _spread(times), "one_render_and_detect": _spread(renders)}


def _spread(times_ms: list[float]) -> dict[str, float]:
    ordered = sorted(times_ms)
    return {
        "median_ms": round(statistics.median(ordered), 2),
        "p95_ms": round(ordered[int(0.95 * (len(ordered) - 1))], 2),
        "max_ms": round(ordered[-1], 2),
        "n": len(ordered),
    }


def real_time_factor(world_path: str | None) -> dict[str, float]:
    """Return sim seconds per wall second over a drive through three rooms and back."""
    sim = Sim(load_world(world_path), skills=SKILLS)
    steps = (
        Step("moveIn", ("kitchen", "study", "door_study_kitchen")),
        Step("moveIn", ("dining_room", "kitchen", "door_kitchen_dining")),
        Step("moveTo", ("dining_table", "dining_room")),
        Step("moveIn", ("kitchen", "dining_room", "door_kitchen_dining")),
        Step("moveIn", ("study", "kitchen", "door_study_kitchen")),
    )
    try:
        started, sim_start = time.perf_counter(), sim.time
        for step in steps:
            sim.execute(step, 120)
        wall = time.perf_counter() - started
        simulated = sim.time - sim_start
    finally:
        sim.close()
    return {
        "sim_s": round(simulated, 2),
        "wall_s": round(wall, 2),
        "real_time_factor": round(simulated / wall, 2),
    }


def scenario(world_path: str | None, name: str) -> dict[str, object]:
    """Return the wall time of one paper scenario run through the default SimRobot."""
    events, steps = SCENARIOS[name]
    world = load_world(world_path)
    started = time.perf_counter()
    with SimRobot(world, load_script(events, world)) as robot:
        built = time.perf_counter() - started
        outcomes = [robot.execute(step, 120) for step in steps]
    return {
        "wall_s": round(time.perf_counter() - started, 2),
        "build_s": round(built, 2),
        "sim_s": round(sum(o.duration_s for o in outcomes), 2),
        "steps": len(steps),
        "outcomes": [o.status.value for o in outcomes],
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--world", default=None)
    parser.add_argument("--looks", type=int, default=30)
    args = parser.parse_args()
    saved = os.dup(1)
    os.dup2(2, 1)  # pybullet prints at C level; stdout carries only the JSON
    try:
        result = {
            "benchmark": "sim",
            "cpus": os.cpu_count(),
            "look": look_latency(args.world, args.looks),
            "drive": real_time_factor(args.world),
            "scenarios": {name: scenario(args.world, name) for name in SCENARIOS},
        }
    finally:
        os.dup2(saved, 1)
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
