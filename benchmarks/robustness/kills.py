"""Family "sigkill": `semplan run --kb K` killed (SIGKILL) at a random moment, then run again.

A person who kills a task (kill -9, a power cut) must find the KB usable: the next
`semplan run` on it reaches its goal. Each trial kills a run of one of several tasks at
a seeded random moment between 0.5 s and 8 s (at most the task's own length, measured
once beforehand, so the kill lands mid-task), then runs a task on the same KB. Trials
come in chains of five on one KB, so what several kills leave behind adds up. A trial
is handled when the run after the kill exits 0 with the goal reached; the KB is lost
when it does not; a simulator child outliving its killed parent is noted.

    python -m benchmarks.robustness.kills [--trials N] [--seed S]   # prints JSON
"""

from __future__ import annotations

import argparse
import json
import os
import random
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import asdict
from pathlib import Path

from benchmarks.robustness.common import (
    SEMPLAN,
    Run,
    Trial,
    frames_json,
    run_semplan,
    semplan_env,
)

FAMILY = "sigkill"
TRIALS = 50
CHAIN = 5
"""Trials in a row on one KB."""
KILL_S = (0.5, 8.0)
RUN_TIMEOUT_S = 120.0


TASKS: dict[str, str] = {
    "bring me a coke": frames_json("bring", "coke", "speaker"),
    "give Mary a book": frames_json("give", "book", "mary"),
    "give James an apple": frames_json("give", "apple", "james"),
    "put a coke on the kitchen table": frames_json("put", "coke", "kitchen_table"),
    "go to the kitchen": frames_json("move", None, "kitchen"),
    "bring me a cup": frames_json("bring", "cup", "speaker"),
    "give Mary two apples": frames_json("give", "apple", "mary", count=2),
}


def trials(workdir: Path, count: int = TRIALS, seed: int = 16) -> Iterator[Trial]:
    """Kill ``count`` runs at seeded random moments, each followed by a run that must succeed."""
    workdir.mkdir(parents=True, exist_ok=True)
    lengths = _task_lengths(workdir)
    pick = random.Random(seed)
    names = sorted(TASKS)
    kbs = workdir / "kbs"
    kbs.mkdir(exist_ok=True)
    for index in range(count):
        kb = kbs / f"chain{index // CHAIN}.sqlite"
        killed = pick.choice(names)
        after = pick.choice(names)
        longest = min(KILL_S[1], max(KILL_S[0], lengths[killed]))
        delay = round(pick.uniform(KILL_S[0], longest), 2)
        yield _trial(workdir, kb, killed, after, delay, index)


def _task_lengths(workdir: Path) -> dict[str, float]:
    """Return each task's wall time on a fresh KB (so kills can land inside it)."""
    lengths = {}
    for name, frames in TASKS.items():
        kb = workdir / "kbs-length" / f"{len(lengths)}.sqlite"
        kb.parent.mkdir(exist_ok=True)
        done = run_semplan(["run", "--kb", str(kb), "--frames", frames], workdir, None, 120)
        lengths[name] = done.seconds
    return lengths


def _trial(workdir: Path, kb: Path, killed: str, after: str, delay: float, index: int) -> Trial:
    landed, orphan = _kill_run(workdir, kb, TASKS[killed], delay)
    again = run_semplan(["run", "--kb", str(kb), "--frames", TASKS[after]], workdir, None)
    reached = again.rc == 0 and _outcome(again) == "reached"
    note = f"killed {killed!r} at {delay} s ({landed}); then {after!r}: " + (
        "reached" if reached else _why(again)
    )
    if orphan:
        note += "; the simulator child outlived its killed parent"
    return Trial(
        name=f"{FAMILY}-{index:02d}",
        handled=reached and not again.crashed,
        crashed=again.crashed,
        hung=again.timed_out,
        data_lost=not reached,
        seconds=again.seconds,
        peak_mb=again.peak_mb,
        note=note,
    )


def _kill_run(workdir: Path, kb: Path, frames: str, delay: float) -> tuple[str, bool]:
    """Start a run, SIGKILL only its own process after ``delay`` s; return where it was
    (its last event, or "finished") and whether a child of it was still alive after."""
    args = [*SEMPLAN, "run", "--kb", str(kb), "--frames", frames]
    process = subprocess.Popen(
        args,
        cwd=workdir,
        env=semplan_env(workdir),
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        text=True,
        start_new_session=True,  # its own process group: children found (and ended) after
    )
    time.sleep(delay)
    finished = process.poll() is not None
    if not finished:
        process.send_signal(signal.SIGKILL)
    out, _ = process.communicate()
    events = [json.loads(line) for line in out.splitlines() if line.startswith("{")]
    landed = "finished" if finished else _last_event(events)
    return landed, _end_group_left(process.pid)


def _last_event(events: list[dict[str, object]]) -> str:
    if not events:
        return "before its first event"
    last = events[-1]
    return f"after {last.get('event') or last.get('outcome')}"


ORPHAN_S = 10.0
"""A simulator child still alive this long after its parent was killed is an orphan (one
building the house notices only when it is done, a few seconds on a busy machine)."""


def _end_group_left(group: int) -> bool:
    """Return True if a process of the killed run's group was alive ORPHAN_S on; end it."""
    deadline = time.monotonic() + ORPHAN_S
    while time.monotonic() < deadline:
        try:
            os.killpg(group, 0)
        except ProcessLookupError:
            return False
        time.sleep(0.1)
    try:
        os.killpg(group, signal.SIGKILL)
    except ProcessLookupError:
        return False
    return True


def _outcome(run: Run) -> str | None:
    for line in reversed(run.stdout.splitlines()):
        if line.startswith("{"):
            value = json.loads(line).get("outcome")
            return str(value) if value is not None else None
    return None


def _why(run: Run) -> str:
    for line in reversed(run.stdout.splitlines()):
        if line.startswith("{"):
            data = json.loads(line)
            return f"exit {run.rc}: {data.get('reason', data)}"
    return f"exit {run.rc}: {run.stderr.strip()[-200:]}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=TRIALS)
    parser.add_argument("--seed", type=int, default=16)
    parser.add_argument("--workdir", type=Path, default=Path("/tmp/semplan-kills"))
    args = parser.parse_args()
    results = list(trials(args.workdir, args.trials, args.seed))
    summary = {
        "family": FAMILY,
        "tried": len(results),
        "handled": sum(t.handled for t in results),
        "crashed": sum(t.crashed for t in results),
        "hung": sum(t.hung for t in results),
        "data_lost": sum(t.data_lost for t in results),
        "orphans": sum("outlived" in t.note for t in results),
        "killed_mid_task": sum("(finished)" not in t.note for t in results),
        "worst_s": round(max((t.seconds for t in results), default=0.0), 2),
        "worst_mb": round(max((t.peak_mb for t in results), default=0.0), 1),
        "failures": [asdict(t) for t in results if not t.handled],
        "notes": [t.note for t in results],
    }
    json.dump(summary, sys.stdout, indent=2)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
