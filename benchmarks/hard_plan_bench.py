"""Harder planning benchmark: random house shapes and goal mixes (benchmarks/hard_houses.py).

    python benchmarks/hard_plan_bench.py [--split dev|test] [--seeds N ...] [--quick]
                                         [--time-limit S] [--fd] [--fd-timeout S]

Prints one JSON object per problem: the problem (seed, rooms, objects, grippers, goals,
closed doors, assumed or known), our status, time (wall and CPU), plan length, stats.optimal and
stats.proved_shortest, and the peak memory of the process that planned it (each
problem plans in a fresh fork, so one problem's memory is not another's). Tune on
the dev seeds (0-23), report the test seeds (1000-1023): each 24 seeds cover every
house size (5/10/20/40 rooms) with every goal count (1-6) once.

With --fd, Fast Downward plans the same problem through the PDDL export: LAMA-first
on the whole house (every object: what it gets without Algorithm 1; lama_over_ours
is its time over ours), A* with LM-cut (blind A* where LM-cut refuses the goal's
axioms) on Algorithm 1's problem; where that finishes, "minimal" says whether our
plan is as short (where it does not, whether ours is proved shortest).
A last line sums up: plans found, times, and how many are minimal.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import re
import resource
import statistics
import sys
import time
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
sys.path[:0] = [str(HERE.parent), str(HERE)]

from hard_houses import make_problem  # noqa: E402
from plan_bench import run_fast_downward  # noqa: E402

from asp.budget import resident_mb  # noqa: E402
from asp.planner import Planner  # noqa: E402
from asp.request import plan_frames  # noqa: E402

SPLITS = {"dev": range(0, 24), "test": range(1000, 1024)}
QUICK_MAX_OBJECTS = 1000
FD_SEARCHES = {
    # (search, every object of the house or Algorithm 1's): LAMA gets the whole house,
    # as a planner on its own would; A* gets the small problem, to finish more often
    # (Algorithm 1 keeps every shortest plan, so the optimal length is the same).
    "lama": (["--alias", "lama-first"], True),
    "optimal": (["--search", "astar(lmcut())"], False),
}
OPTIMAL_FALLBACK = ["--search", "astar(blind())"]
"""LM-cut refuses axioms (a goal "two of these three apples" is a disjunction, which
the translator makes axioms of); blind search takes them and is as optimal."""


def plan_one(seed: int, limit: float, max_objects: int | None) -> dict[str, Any]:
    """Build and plan the problem of ``seed``; run in a child process of its own."""
    before_mb = resident_mb()
    problem = make_problem(seed, max_objects)
    began = time.process_time()
    result = plan_frames(problem.frames, problem.snapshot, Planner(time_limit_s=limit))
    record: dict[str, Any] = problem.label()
    record.update(
        status=result.status.value,
        time_s=round(result.stats.time_s, 3),
        # CPU seconds: on a shared machine the wall time also counts the others' work
        cpu_s=round(time.process_time() - began, 3),
        prepare_s=round(result.stats.prepare_s, 3),
        ground_s=round(result.stats.ground_s, 3),
        solve_s=round(result.stats.solve_s, 3),
        plan_length=len(result.steps),
        room_travel=result.stats.room_travel,
        optimal=result.stats.optimal,
        proved_shortest=result.stats.proved_shortest,
        peak_rss_mb=round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1),
        grown_mb=round(resident_mb() - before_mb, 1),
    )
    if not result.solved:
        record["explanation"] = result.explanation
    return record


def _child(seed: int, limit: float, max_objects: int | None, queue: Any) -> None:
    try:
        queue.put(plan_one(seed, limit, max_objects))
    except Exception as error:  # the benchmark reports it and goes on
        queue.put({"seed": seed, "status": "crashed", "error": f"{type(error).__name__}: {error}"})


def plan_in_fork(seed: int, limit: float, max_objects: int | None) -> dict[str, Any]:
    context = multiprocessing.get_context("fork")
    queue = context.Queue()
    child = context.Process(target=_child, args=(seed, limit, max_objects, queue))
    child.start()
    try:
        record: dict[str, Any] = queue.get(timeout=limit * 3 + 60)
    except Exception:
        record = {"seed": seed, "status": "hung"}
    child.join(5)
    if child.is_alive():
        child.kill()
    return record


def run_fd(
    seed: int, max_objects: int | None, search: list[str], timeout: float, everything: bool
) -> dict[str, Any]:
    """Run Fast Downward on the PDDL of ``seed``'s problem: with every object of the
    house (``everything``: what a planner without Algorithm 1 gets), or only those
    Algorithm 1 keeps (the problem our planner solves)."""
    from asp.goals import make_goal
    from asp.initial_state import build_problem

    problem = make_problem(seed, max_objects)
    planning = build_problem(
        make_goal(problem.frames, problem.snapshot), problem.snapshot, everything=everything
    )
    files = ["domain.pddl", "problem.pddl"]
    arguments = [*files, *search] if search[0] == "--search" else [*search[:2], *files]
    try:
        done = run_fast_downward(planning, arguments, timeout)
    except FileNotFoundError as missing:
        return {"status": str(missing)}
    if done is None:
        return {"status": "timeout", "time_s": timeout}
    stdout, returncode, elapsed = done
    length = re.search(r"Plan length: (\d+) step", stdout)
    if length is None:
        reason = re.findall(r"^.*(?:unsupported|Error|error).*$", stdout, re.MULTILINE)
        return {"status": f"failed (exit {returncode})", "why": reason[-1:] or None}
    return {"status": "solved", "time_s": round(elapsed, 3), "plan_length": int(length.group(1))}


def compare(record: dict[str, Any], fd: dict[str, dict[str, Any]]) -> None:
    """Add FD's figures and whether our plan is minimal to ``record``."""
    record["fd_lama"] = fd["lama"]
    record["fd_optimal"] = fd["optimal"]
    ours = record.get("time_s")
    lama = fd["lama"].get("time_s")
    if record.get("status") == "solved" and isinstance(lama, float) and ours:
        # a LAMA cut off at the timeout was at least that much slower
        key = "lama_over_ours" if fd["lama"]["status"] == "solved" else "lama_over_ours_at_least"
        record[key] = round(lama / ours, 1)
    optimal = fd["optimal"].get("plan_length")
    if record.get("status") != "solved":
        record["minimal"] = None
    elif optimal is not None:
        record["minimal"] = record["plan_length"] == optimal
    else:
        record["minimal"] = bool(record.get("proved_shortest")) or None


def summary(records: list[dict[str, Any]]) -> dict[str, Any]:
    solved = [r for r in records if r.get("status") == "solved"]
    times = sorted(r["time_s"] for r in solved)
    many = [r for r in solved if len(r["goals"]) > 4]
    few = [r for r in solved if len(r["goals"]) <= 4]
    out: dict[str, Any] = {
        "summary": True,
        "problems": len(records),
        "solved": len(solved),
        "optimal": sum(1 for r in solved if r["optimal"]),
        "proved_shortest": sum(1 for r in solved if r["proved_shortest"]),
        "median_time_s": round(statistics.median(times), 3) if times else None,
        "median_cpu_s": round(statistics.median(r["cpu_s"] for r in solved), 3) if solved else None,
        "max_cpu_s": max((r["cpu_s"] for r in solved), default=None),
        "max_time_s": times[-1] if times else None,
        "over_1s_with_4_goals_or_fewer": sum(1 for r in few if r["time_s"] > 1.0)
        + sum(1 for r in records if r.get("status") != "solved" and len(r.get("goals", ())) <= 4),
        "over_3s_with_5_or_6_goals": sum(1 for r in many if r["time_s"] > 3.0)
        + sum(1 for r in records if r.get("status") != "solved" and len(r.get("goals", ())) > 4),
        "max_peak_rss_mb": max((r.get("peak_rss_mb", 0) for r in records), default=0),
    }
    judged = [r for r in records if r.get("minimal") is not None]
    if judged:
        out["minimal"] = f"{sum(1 for r in judged if r['minimal'])}/{len(judged)}"
    out["by_goals"] = breakdown(records, lambda r: len(r.get("goals", ())))
    out["by_rooms"] = breakdown(records, lambda r: r.get("rooms", 0))
    return out


def breakdown(records: list[dict[str, Any]], key: Any) -> dict[str, dict[str, Any]]:
    """Return, for each value of ``key`` (goal count, house size), how many problems
    were solved, the median and worst time, and how many plans are minimal (of those
    judged) or proved optimal."""
    groups: dict[int, list[dict[str, Any]]] = {}
    for record in records:
        groups.setdefault(key(record), []).append(record)
    out = {}
    for value, group in sorted(groups.items()):
        solved = [r for r in group if r.get("status") == "solved"]
        times = [r["time_s"] for r in solved]
        judged = [r for r in group if r.get("minimal") is not None]
        out[str(value)] = {
            "solved": f"{len(solved)}/{len(group)}",
            "median_time_s": round(statistics.median(times), 3) if times else None,
            "max_time_s": max(times, default=None),
            "optimal": sum(1 for r in solved if r["optimal"]),
            "minimal": (f"{sum(1 for r in judged if r['minimal'])}/{len(judged)}"
                        if judged else None),
        }
    return out


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--split", choices=sorted(SPLITS), default="test")
    parser.add_argument("--seeds", type=int, nargs="+", metavar="N", help="these seeds only")
    parser.add_argument(
        "--quick", action="store_true",
        help=f"every other seed, at most {QUICK_MAX_OBJECTS} objects",
    )
    parser.add_argument("--time-limit", type=float, default=10.0, metavar="S")
    parser.add_argument("--fd", action="store_true", help="also run Fast Downward side by side")
    parser.add_argument("--fd-timeout", type=float, default=60.0, metavar="S")
    args = parser.parse_args()

    seeds = list(args.seeds or SPLITS[args.split])
    max_objects = None
    if args.quick:
        seeds, max_objects = seeds[::2], QUICK_MAX_OBJECTS
    records = []
    for seed in seeds:
        record = plan_in_fork(seed, args.time_limit, max_objects)
        if args.fd:
            fd = {name: run_fd(seed, max_objects, search, args.fd_timeout, everything)
                  for name, (search, everything) in FD_SEARCHES.items()}
            if "unsupported" in str(fd["optimal"].get("why")):
                fd["optimal"] = run_fd(seed, max_objects, OPTIMAL_FALLBACK, args.fd_timeout, False)
                fd["optimal"]["search"] = "blind"
            compare(record, fd)
        records.append(record)
        print(json.dumps(record), flush=True)
    print(json.dumps(summary(records)), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
