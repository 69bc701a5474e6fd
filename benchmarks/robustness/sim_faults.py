"""Family "sim_faults": the simulator child killed, stopped whole or hung mid-task.

`semplan run --events F` with a scripted kill_sim, freeze_sim or hang_sim at the start
of step 1 to 4 of one of several tasks. A person must hear once, in plain words, that
the simulator stopped, and get the prompt back within seconds: not after the 65 s step
watchdog, not after retries against a dead child ("the simulated robot is closed (2
attempts)" was the old ending). A trial is handled when the run exits 1 (goal not
reached), its outcome says "the simulator stopped" and its events say it nowhere
else, nothing says "closed" or "attempts", and it ends within HANDLED_S.

    python -m benchmarks.robustness.sim_faults [--trials N]   # prints JSON
"""

from __future__ import annotations

import argparse
import itertools
import json
from collections.abc import Iterator
from dataclasses import asdict
from pathlib import Path

from benchmarks.robustness.common import Trial, frames_json, run_semplan

FAMILY = "sim_faults"
FAULTS = ("kill_sim", "freeze_sim", "hang_sim")
STEPS = (1, 2, 3, 4)
HANDLED_S = 30.0
"""Start-up, the steps before the fault, and the watchdog's 3-4 s, with room to spare."""
RUN_TIMEOUT_S = 120.0
EXIT_NOT_REACHED = 1


TASKS: dict[str, str] = {
    "bring me a book": frames_json("bring", "book", "speaker"),
    "give Mary a book": frames_json("give", "book", "mary"),
    "put a book on the desk": frames_json("put", "book", "desk"),
}


def trials(workdir: Path, count: int | None = None) -> Iterator[Trial]:
    """Run each fault at each step of each task (the first ``count`` of them)."""
    cases = list(itertools.product(FAULTS, STEPS, TASKS.items()))
    for fault, step, (words, frames) in cases[:count]:
        name = f"{fault} at step {step}: {words}"
        events = workdir / f"{fault}_{step}.yaml"
        events.write_text(f"- {{when: {{step: {step}}}, do: {fault}}}\n", encoding="utf-8")
        run = run_semplan(
            ["run", "--frames", frames, "--events", str(events)], workdir, timeout=RUN_TIMEOUT_S
        )
        yield _judge(name, run.rc, run.stdout, run.seconds, run.peak_mb, run.timed_out, run.crashed)


def _judge(
    name: str,
    rc: int,
    stdout: str,
    seconds: float,
    peak_mb: float,
    timed_out: bool,
    crashed: bool,
) -> Trial:
    lines = [json.loads(line) for line in stdout.splitlines() if line.startswith("{")]
    outcome: dict[str, object] = next((x for x in reversed(lines) if "outcome" in x), {})
    reason = str(outcome.get("reason", ""))
    said = stdout.count("simulator stopped")
    told = "simulator stopped" in reason
    # The outcome line and the goal_failed event carry the same words: two mentions.
    once = said <= 2
    stale = "closed" in stdout or "attempts)" in stdout
    quick = seconds <= HANDLED_S
    handled = rc == EXIT_NOT_REACHED and told and once and not stale and quick and not timed_out
    note = reason if handled else f"rc={rc} mentions={said} stale={stale} reason={reason!r}"
    return Trial(
        name,
        handled=handled,
        crashed=crashed and not timed_out,
        hung=timed_out or not quick,
        seconds=round(seconds, 2),
        peak_mb=round(peak_mb, 1),
        note=note[:300],
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=None, help="only the first N cases")
    parser.add_argument("--workdir", type=Path, default=Path("/tmp/semplan-sim-faults"))
    args = parser.parse_args()
    args.workdir.mkdir(parents=True, exist_ok=True)
    results = [asdict(t) for t in trials(args.workdir, args.trials)]
    summary = {
        "family": FAMILY,
        "tried": len(results),
        "handled": sum(r["handled"] for r in results),
        "crashed": sum(r["crashed"] for r in results),
        "hung": sum(r["hung"] for r in results),
        "worst_s": max((r["seconds"] for r in results), default=0.0),
        "trials": results,
    }
    print(json.dumps(summary, indent=2))


if __name__ == "__main__":
    main()
