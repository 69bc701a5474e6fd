"""The five scenarios of the paper (section VII) with the real planner and SimRobot.

Prints one JSON object per scenario: wall time, actions taken against the shortest
plan in hindsight (planned with the whole truth known and no faults), replans and
their latency, places searched; then one object with the planning latency (median
and max over every plan and replan made). Scenarios 2-4 follow scenario 1 and 5
follows 1 on the same KB, as in the paper: the KB persists between tasks; each
scenario gets a fresh simulated house whose truth is what earlier scenarios left, set
up with scripted events.

With a second planner the executive plans a search's next step while the robot
looks (asp/run/foresight.py), as the chat does; each row says how many replans used
that plan and how many found the KB other than foreseen. ``--no-foresight`` plans
every replan when it is needed, for the comparison (note ``uptime``: on a shared
machine the latencies move by 2-3x with the load). ``--busy N`` keeps N processes
spinning beside it: the actions taken must not change with the load (issue 14), only
the times.

    python benchmarks/scenario_bench.py [--only N ...] [--no-foresight] [--busy N]
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import multiprocessing
import shutil
import statistics
import sys
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

# The code of the checkout this script is in, not the one installed (the editable
# install points at the main tree): run from an old checkout, it measured the main one.
sys.path[:0] = [str(Path(__file__).resolve().parents[1])]

from asp.goals import make_goal  # noqa: E402
from asp.initial_state import build_problem  # noqa: E402
from asp.planner import Planner  # noqa: E402
from asp.run.bookkeeping import adopt, give_up_place  # noqa: E402
from asp.run.events import Conflict, ExecutiveEvent, Opportunity, Replanned, StepStarted  # noqa: E402
from asp.run.executive import Executive  # noqa: E402
from asp.run.foresight import Foresight  # noqa: E402
from asp.run.task import Limits  # noqa: E402
from kb.facts import Fact, Pred  # noqa: E402
from kb.frames import Action, Frame  # noqa: E402
from kb.store import KnowledgeBase  # noqa: E402
from kb.world import load_world  # noqa: E402
from kb.worldspec import ObjectSpec, WorldSpec  # noqa: E402
from sim.robot import SimRobot  # noqa: E402
from sim.script import load_script  # noqa: E402


@dataclasses.dataclass(frozen=True)
class Scenario:
    number: int
    name: str
    frames: tuple[Frame, ...]
    events: tuple[dict[str, Any], ...] = ()
    after: int | None = None
    """The scenario whose KB this one starts from."""


def _bring(thing: str, source: str | None = None) -> Frame:
    return Frame(Action.BRING, object=thing, source=source, goal="speaker")


def _add(thing: str, kind: str, on: str, colour: str, size: str) -> dict[str, Any]:
    return {
        "do": "add",
        "object": {"id": thing, "type": kind, "on": on, "colour": colour, "size": size},
    }


SCENARIOS = (
    Scenario(1, "vague information", (_bring("coke", "kitchen"),)),
    Scenario(2, "wrong information", (_bring("cup", "living_table"),), after=1),
    Scenario(
        3,
        "disappearing target",
        (_bring("coke"),),
        # Scenario 1 took one coke; the other is gone too; two wait on the dining table.
        events=(
            {"do": "remove", "object": "coke1"},
            {"do": "remove", "object": "coke2"},
            _add("coke3", "coke", "dining_table", "red", "small"),
            _add("coke4", "coke", "dining_table", "red", "small"),
        ),
        after=2,
    ),
    Scenario(
        4,
        "unexpected target",
        (_bring("coke"), _bring("beer")),
        # As in transcripts/scenario4_unexpected_target.yaml: our robot sees the cupboard
        # from the study through the open door, so the remembered beer is gone too.
        events=(
            {"do": "remove", "object": "coke1"},
            {"do": "remove", "object": "coke2"},
            {"do": "remove", "object": "beer1"},
            _add("coke4", "coke", "dining_table", "red", "small"),
            _add("beer2", "beer", "dining_table", "brown", "medium"),
        ),
        after=3,
    ),
    Scenario(
        5,
        "failed grasp",
        (_bring("bowl"),),
        events=({"do": "fail_grasp", "object": "bowl1", "times": 2},),
        after=1,
    ),
)


def truth_after(world: WorldSpec, events: Sequence[dict[str, Any]]) -> WorldSpec:
    """Return the world with its knowledge replaced by the truth after the start events."""
    objects = {o.id: o for o in world.truth.objects}
    for event in events:
        if event["do"] == "remove":
            objects.pop(event["object"], None)
        elif event["do"] == "add":
            spec = event["object"]
            objects[spec["id"]] = ObjectSpec(
                spec["id"], spec["type"], spec["on"], spec["colour"], spec["size"], None, None
            )
    truth = dataclasses.replace(world.truth, objects=tuple(objects.values()))
    return dataclasses.replace(world, knowledge=truth, assumptions=())


def hindsight_steps(world: WorldSpec, scenario: Scenario, planner: Planner) -> int | None:
    """Return the length of the shortest plan had the robot known the whole truth."""
    with KnowledgeBase.from_world(truth_after(world, scenario.events)) as kb:
        snapshot = kb.snapshot()
        result = planner.plan(build_problem(make_goal(scenario.frames, snapshot), snapshot))
    return len(result.steps) if result.solved else None


def run_scenario(
    world: WorldSpec,
    kb: KnowledgeBase,
    scenario: Scenario,
    planner: Planner,
    foresight: Planner | None = None,
) -> tuple[dict[str, Any], list[float], list[float]]:
    events: list[ExecutiveEvent] = []
    robot = SimRobot(world, load_script(list(scenario.events), world))
    limits = Limits(task_timeout_s=120.0)
    try:
        executive = Executive(kb, robot, planner, [events.append], limits, foresight=foresight)
        began = time.perf_counter()
        outcome = executive.run(scenario.frames)
        wall = time.perf_counter() - began
    finally:
        robot.close()
    replans = [e.planning_s for e in events if isinstance(e, Replanned)]
    actions = [
        f"{e.step.action}({','.join(e.step.args)})" for e in events if isinstance(e, StepStarted)
    ]
    row = {
        "scenario": scenario.number,
        "name": scenario.name,
        "outcome": outcome.status.value,
        "reason": outcome.reason,
        "wall_s": round(wall, 2),
        "actions_taken": outcome.steps_taken,
        "shortest_in_hindsight": hindsight_steps(world, scenario, planner),
        "replans": outcome.replans,
        "replanning": _stats(replans),
        "planned_ahead": _ahead(executive),
        "places_searched": list(outcome.searched),
        "conflicts": sum(isinstance(e, Conflict) for e in events),
        "conflicts_on_later_steps": sum(isinstance(e, Conflict) and e.later for e in events),
        "opportunities": [
            {"thing": e.thing, "instead_of": e.instead_of, "adopted": e.adopted}
            for e in events
            if isinstance(e, Opportunity)
        ],
        "actions": actions,
    }
    return row, list(executive.last_planning_s), replans


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", type=int, nargs="*", help="scenario numbers to run")
    parser.add_argument(
        "--no-foresight",
        action="store_true",
        help="plan every replan when it is needed, not while the robot looks",
    )
    parser.add_argument(
        "--busy", type=int, default=0, metavar="N", help="keep N processes spinning meanwhile"
    )
    args = parser.parse_args(argv)
    spinners = [multiprocessing.Process(target=_spin, daemon=True) for _ in range(args.busy)]
    for spinner in spinners:
        spinner.start()
    try:
        return _run(args)
    finally:
        for spinner in spinners:
            spinner.terminate()


def _spin() -> None:
    """Load a core (for --busy)."""
    while True:
        pass


def _run(args: argparse.Namespace) -> int:
    world = load_world()
    planner = Planner(time_limit_s=20.0)
    foresight = None if args.no_foresight else Planner(time_limit_s=20.0)
    wanted = set(args.only or [s.number for s in SCENARIOS])
    needed = _with_predecessors(wanted)
    planning: list[float] = []
    replanning: list[float] = []
    with tempfile.TemporaryDirectory() as folder:
        for scenario in SCENARIOS:
            if scenario.number not in needed:
                continue
            path = Path(folder) / f"after{scenario.number}.sqlite"
            if scenario.after is not None:
                # Each scenario starts from a copy of the KB its predecessor left, so
                # branches (5 after 1, 2 after 1) do not see each other's tasks.
                shutil.copyfile(Path(folder) / f"after{scenario.after}.sqlite", path)
            with KnowledgeBase(path) as kb:
                if scenario.after is None:
                    kb.reset(world)
                row, plans, replans = run_scenario(world, kb, scenario, planner, foresight)
            planning += plans
            replanning += replans
            if scenario.number in wanted:
                print(json.dumps(row), flush=True)
    latency = _latency(planning, replanning)
    latency["foresight"] = not args.no_foresight
    latency["busy"] = args.busy
    latency["mid_task_replan"] = replan_latency(world, planner, foresight)
    print(json.dumps(latency), flush=True)
    return 0


def replan_latency(
    world: WorldSpec, planner: Planner, foresight: Planner | None, repeats: int = 20
) -> dict[str, Any]:
    """Return the time of a replan in the default house, mid-task, as in scenario 1.

    The robot stands at the kitchen table, found no coke there, and plans again: KB
    snapshot, goal, Algorithm 1 and clingo, as the executive does after a conflict.
    With ``foresight`` the replan is also timed as the executive makes it with a plan
    made while the robot looked (asp/run/foresight.py): the look-ahead starts when
    the search starts and is done by the time the robot has looked.
    """
    frames = (_bring("coke", "kitchen"),)
    with KnowledgeBase.from_world(world) as kb:
        kb.believe(Fact(Pred.IN_ROOM, ("robot", "kitchen")), 1.0)
        kb.believe(Fact(Pred.IS_NEAR, ("robot", "kitchen_table")), 1.0)
        goal = make_goal(frames, kb.snapshot())
        # the plan it followed, in the KB as the executive keeps it, and then its miss
        searching = build_problem(goal, kb.snapshot())
        adopted = adopt(kb, searching, planner.plan(searching))
        before, steps = adopted.snapshot, adopted.steps
        look_at = next(s for s in steps if s.action == "findObj")
        give_up_place(kb, look_at.args[0], look_at.args[1])
        times, prepare, ahead_times = [], [], []
        for _ in range(repeats):
            began = time.perf_counter()
            problem = build_problem(goal, kb.snapshot())
            prepared = time.perf_counter()
            result = planner.plan(problem)
            times.append(time.perf_counter() - began)
            prepare.append(prepared - began)
        if foresight is not None:
            look = Foresight(foresight)
            for _ in range(repeats):
                look.look_ahead(steps, before, lambda known: build_problem(goal, known))
                time.sleep(0.3)  # the robot looking at the kitchen table
                began = time.perf_counter()
                problem = build_problem(goal, kb.snapshot())
                ahead = look.take(problem)
                replan = ahead if ahead is not None else planner.plan(problem)
                ahead_times.append(time.perf_counter() - began)
                assert len(replan.steps) == len(result.steps), "a plan made ahead of another length"
    row: dict[str, Any] = {
        "replan_ms_median": round(statistics.median(times) * 1000, 1),
        "replan_ms_max": round(max(times) * 1000, 1),
        "of_which_snapshot_and_algorithm1_ms_median": round(statistics.median(prepare) * 1000, 1),
    }
    if foresight is not None:
        row["planned_ahead"] = {
            "replan_ms_median": round(statistics.median(ahead_times) * 1000, 1),
            "replan_ms_max": round(max(ahead_times) * 1000, 1),
            "used": look.hits,
            "differed": look.misses,
        }
    return {**row, "plan_steps": len(result.steps), "repeats": repeats, "target_ms": 100}


def _with_predecessors(wanted: set[int]) -> set[int]:
    by_number = {s.number: s for s in SCENARIOS}
    needed = set()
    for number in wanted:
        while number is not None and number in by_number:
            needed.add(number)
            number = by_number[number].after  # type: ignore[assignment]
    return needed


def _ahead(executive: Executive) -> dict[str, int] | None:
    """How many replans took the plan made while the robot looked, and how many not."""
    ahead = executive.foresight
    return None if ahead is None else {"used": ahead.hits, "differed": ahead.misses}


def _stats(values: list[float]) -> dict[str, float | int]:
    if not values:
        return {"n": 0}
    return {
        "n": len(values),
        "median_ms": round(statistics.median(values) * 1000, 1),
        "max_ms": round(max(values) * 1000, 1),
    }


def _latency(planning: list[float], replanning: list[float]) -> dict[str, Any]:
    return {"planning": _stats(planning), "replanning": _stats(replanning), "house": "default"}


if __name__ == "__main__":
    sys.exit(main())
