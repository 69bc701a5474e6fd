"""Family "limits": commands so big that planning them would outrun the time or memory.

Each command goes through `semplan plan TEXT` (the path `run` and the chat share). It
is handled when an answer comes (a plan, or a reason in words) with the planning
inside the time limit plus 2 s, the process under 2 GB, and a message that is true:
a timeout that stopped grounding early must not claim it searched every horizon.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path

from benchmarks.robustness.common import Run, Trial, run_semplan

FAMILY = "limits"

TIME_LIMIT_S = 10.0
MEMORY_LIMIT_MB = 2048.0

COMMANDS = (
    "give Mary 20 apples and give James 20 oranges and bring me 20 cokes",
    "give Mary 20 apples and give James 20 oranges",
    "give Mary 10 apples and give James 10 oranges and bring me 10 cokes",
    "bring me 10 cokes",
    "give Mary 10 apples",
    "bring me 1000000 cokes",
    "give Mary 3 apples and give James 3 oranges and bring me 4 cokes",
    "give Mary 3 apples and give James 3 oranges and bring me 3 cokes",
    "give Mary 5 apples and give James 5 oranges",
    "give Mary two apples, give James two oranges, bring me two cokes and give Alex two cups",
    "bring me a coke, a beer, a pepsi, a cup, a bowl, an apple, an orange, a book, a remote",
    "give Mary a coke and give James a beer and give Alex a pepsi and give Lisa a water",
)


def trials(workdir: Path) -> Iterator[Trial]:
    for text in COMMANDS:
        run = run_semplan(["plan", text, "--time-limit", str(TIME_LIMIT_S)], workdir)
        yield judge(text, run)


def judge(text: str, run: Run) -> Trial:
    name = text if len(text) <= 60 else text[:57] + "..."
    if run.timed_out:
        return Trial(name, handled=False, hung=True, seconds=run.seconds, note="no answer")
    try:
        answer = json.loads(run.stdout)
    except ValueError:
        return Trial(name, handled=False, crashed=True, seconds=run.seconds, note=run.stderr[-200:])
    stats = answer.get("stats") or {}
    planning_s = float(stats.get("time_s", 0.0))
    message = answer.get("message") or answer.get("explanation") or ""
    status = answer.get("status")
    within = planning_s <= TIME_LIMIT_S + 2.0 and run.peak_mb < MEMORY_LIMIT_MB
    # a timeout cut short before the lower bound must say so, not "no plan of up to N"
    true_words = status != "timeout" or "too big" in message or "found no plan" in message
    spoken = status == "solved" or bool(message)
    return Trial(
        name,
        handled=within and true_words and spoken and not run.crashed,
        crashed=run.crashed,
        seconds=run.seconds,
        peak_mb=run.peak_mb,
        note=f"{status} in {planning_s:.2f} s: {message or len(answer.get('steps', []))}",
    )
