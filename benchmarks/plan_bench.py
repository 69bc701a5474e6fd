"""Planning benchmark: plan time, grounding vs solving, plan length, memory; JSON out.

    python benchmarks/plan_bench.py [--quick] [--fd] [--fd-timeout S] [--repeat N]
                                    [--prove] [--prove-limit S]

Prints one JSON object per line: the default house tasks (median of --repeat runs),
then generated houses (rooms 5 to 40, objects 10 to 5,000, 1 to 4 deliveries, with
and without assumptions). With --fd, Fast Downward (up-fast-downward, LAMA first)
runs on the exported PDDL of the same problem, once with every object (what a planner
without Algorithm 1 gets) and once with the relevant ones, and the ratio is printed.
With --prove, every plan made room to room is checked door by door for a shorter one
("prove": how long that took, the length it proved shortest, or "unproved" when
--prove-limit ran out first).
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import re
import resource
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path[:0] = [str(HERE.parent), str(HERE)]

from houses import deliveries, make_house  # noqa: E402

from asp.goals import make_goal  # noqa: E402
from asp.initial_state import Problem, build_problem  # noqa: E402
from asp.pddl import domain_pddl, problem_pddl  # noqa: E402
from asp.planner import Planner  # noqa: E402
from asp.request import plan_frames  # noqa: E402
from kb.frames import Action, Attr, Frame, Modifier  # noqa: E402
from kb.snapshot import KnowledgeSnapshot  # noqa: E402

DEFAULT_TASKS = {
    "bring me a coke": [Frame(Action.BRING, object="coke", source="kitchen")],
    "give mary her book": [Frame(Action.GIVE, object="marys_book", goal="mary")],
    "bring me book1 and give mary her book": [
        Frame(Action.BRING, object="book1"),
        Frame(Action.GIVE, object="marys_book", goal="mary"),
    ],
    "bring me a coke and give mary her book": [
        Frame(Action.BRING, object="coke", source="kitchen"),
        Frame(Action.GIVE, object="marys_book", goal="mary"),
    ],
    "give mary two apples": [
        Frame(
            Action.GIVE, object="apple", goal="mary", modifiers=(Modifier(Attr.NUMBER, "apple", 2),)
        )
    ],
    "give mary a coke and james an apple, bring me a pepsi": [
        Frame(Action.GIVE, object="coke", goal="mary"),
        Frame(Action.GIVE, object="apple", goal="james"),
        Frame(Action.BRING, object="pepsi"),
    ],
    "give mary a coke, james an apple and alex a book, bring me a pepsi": [
        Frame(Action.GIVE, object="coke", goal="mary"),
        Frame(Action.GIVE, object="apple", goal="james"),
        Frame(Action.BRING, object="pepsi"),
        Frame(Action.GIVE, object="book", goal="alex"),
    ],
}

GENERATED = [(5, 10), (10, 1000), (20, 2000), (40, 5000)]


def peak_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def cpu_s() -> float:
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime


def run_ours(
    frames: list[Frame], snapshot: KnowledgeSnapshot, limit: float, repeat: int
) -> dict[str, object]:
    times, cpu, results = [], [], []
    for _ in range(repeat):
        began = cpu_s()
        result = plan_frames(frames, snapshot, Planner(time_limit_s=limit))
        cpu.append(cpu_s() - began)
        times.append(result.stats.time_s)
        results.append(result)
    last = results[-1]
    return {
        "status": last.status.value,
        "plan_length": len(last.steps),
        "median_time_s": round(statistics.median(times), 4),
        "median_cpu_s": round(statistics.median(cpu), 4),
        "prepare_s": round(last.stats.prepare_s, 4),
        "ground_s": round(last.stats.ground_s, 4),
        "solve_s": round(last.stats.solve_s, 4),
        "atoms": last.stats.atoms,
        "travel": "room to room" if last.stats.room_travel else "door by door",
        "proved_shortest": last.stats.proved_shortest,
        "peak_rss_mb": round(peak_rss_mb(), 1),
    }


def prove(frames: list[Frame], snapshot: KnowledgeSnapshot, limit: float) -> dict[str, object]:
    """Check a room-to-room plan door by door: the length proved shortest, and the time."""
    result = plan_frames(frames, snapshot, Planner(time_limit_s=limit, prove=True))
    return {
        "proved_length": len(result.steps) if result.stats.proved_shortest else "unproved",
        "time_s": round(result.stats.time_s, 2),
    }


def fast_downward_script() -> Path | None:
    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or not spec.submodule_search_locations:
        return None
    script = Path(spec.submodule_search_locations[0]) / "downward" / "fast-downward.py"
    return script if script.is_file() else None


def run_fast_downward(
    problem: Problem, arguments: list[str], timeout: float
) -> tuple[str, int, float] | None:
    """Run Fast Downward (``arguments`` after its script; the files are domain.pddl and
    problem.pddl) on the PDDL of ``problem``; return its output, exit code and wall
    time, or None when it ran past ``timeout``. Raises FileNotFoundError if it is not
    installed."""
    script = fast_downward_script()
    if script is None:
        raise FileNotFoundError("not installed (pip install up-fast-downward==1.0.0)")
    with tempfile.TemporaryDirectory() as folder:
        (Path(folder) / "domain.pddl").write_text(domain_pddl())
        (Path(folder) / "problem.pddl").write_text(problem_pddl(problem))
        command = [sys.executable, str(script), *arguments]
        began = time.perf_counter()
        # A session of its own, so that a timeout stops the translator and search too.
        with subprocess.Popen(
            command,
            cwd=folder,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
            start_new_session=True,
        ) as process:
            try:
                stdout, _ = process.communicate(timeout=timeout)
            except subprocess.TimeoutExpired:
                os.killpg(process.pid, signal.SIGKILL)
                process.communicate()
                return None
        return stdout, process.returncode, time.perf_counter() - began


def run_fd(problem: Problem, timeout: float) -> dict[str, object]:
    arguments = ["--alias", "lama-first", "domain.pddl", "problem.pddl"]
    try:
        done = run_fast_downward(problem, arguments, timeout)
    except FileNotFoundError as missing:
        return {"status": str(missing)}
    if done is None:
        return {"status": "timeout", "time_s": timeout}
    stdout, returncode, elapsed = done
    length = re.search(r"Plan length: (\d+) step", stdout)
    translate = re.search(r"Done! \[([\d.]+)s CPU", stdout)
    return {
        "status": "solved" if length else f"failed (exit {returncode})",
        "time_s": round(elapsed, 3),
        "translate_s": float(translate.group(1)) if translate else None,
        "plan_length": int(length.group(1)) if length else None,
        "objects": len(problem.ids()),
    }


def emit(record: dict[str, object]) -> None:
    print(json.dumps(record), flush=True)


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--quick", action="store_true", help="small houses and one delivery only")
    parser.add_argument("--fd", action="store_true", help="also run Fast Downward side by side")
    parser.add_argument("--fd-timeout", type=float, default=120.0, metavar="S")
    parser.add_argument("--time-limit", type=float, default=30.0, metavar="S")
    parser.add_argument("--repeat", type=int, default=5, metavar="N")
    parser.add_argument(
        "--prove", action="store_true", help="check room-to-room plans door by door"
    )
    parser.add_argument("--prove-limit", type=float, default=600.0, metavar="S")
    args = parser.parse_args()

    from kb.store import KnowledgeBase
    from kb.world import load_world

    with KnowledgeBase.from_world(load_world()) as kb:
        house = kb.snapshot()
    for name, frames in DEFAULT_TASKS.items():
        record = {"house": "default", "task": name}
        record.update(run_ours(frames, house, args.time_limit, args.repeat))
        if args.prove and record["travel"] == "room to room":
            record["prove"] = prove(frames, house, args.prove_limit)
        emit(record)

    sizes = GENERATED[:2] if args.quick else GENERATED
    counts = (1,) if args.quick else (1, 2, 4)
    for rooms, objects in sizes:
        base = make_house(rooms, objects)
        for count in counts:
            for assumed in (False, True):
                generated, frames = deliveries(base, count, assumed)
                record: dict[str, object] = {
                    "house": f"{rooms} rooms / {objects} objects",
                    "deliveries": count,
                    "assumptions": assumed,
                }
                record.update(
                    run_ours(
                        frames,
                        generated.snapshot,
                        args.time_limit,
                        1 if objects > 100 else args.repeat,
                    )
                )
                if args.prove and record["travel"] == "room to room":
                    record["prove"] = prove(frames, generated.snapshot, args.prove_limit)
                if args.fd and count == 1 and not assumed:
                    goal = make_goal(frames, generated.snapshot)
                    full = run_fd(
                        build_problem(goal, generated.snapshot, everything=True), args.fd_timeout
                    )
                    relevant = run_fd(build_problem(goal, generated.snapshot), args.fd_timeout)
                    record["fd_full"] = full
                    record["fd_relevant"] = relevant
                    ours = float(str(record["median_time_s"]))
                    fd_time = full.get("time_s")
                    if isinstance(fd_time, float) and ours > 0:
                        record["fd_full_over_ours"] = round(fd_time / ours, 1)
                emit(record)
    return 0


if __name__ == "__main__":
    sys.exit(main())
