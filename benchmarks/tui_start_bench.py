"""How soon after launch does the chat answer a command typed at once?

Each run starts a fresh Python process that opens the real chat (chatbot.app over
chatbot.backend.SimBackend: stanza, dialogue, clingo, pybullet in its child process)
headless under App.run_test, with a temporary KB, and types "bring me a coke" as soon
as the first screen is up, as an impatient person would. The child reports wall-clock
times; this process measures from just before it spawned the child, so interpreter
start and imports count. The target is an answer within 4 s of launch. Prints JSON.

    python benchmarks/tui_start_bench.py [--runs 3] [--rerun off|save]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
COMMAND = "bring me a coke"
TARGET_S = 4.0
TIMEOUT_S = 300.0
PHASES = ("imported", "first_screen", "ready", "answered")


def child(rerun: str) -> None:
    """Run the chat once; print one JSON line of wall-clock times."""
    times: dict[str, float] = {}
    import asyncio

    sys.path.insert(0, str(ROOT))
    from chatbot.app import make_app
    from chatbot.backend import GREETING, SimBackend
    from chatbot.session import Emit, RerunMode, RerunTarget, RobotSaid, SessionEvent
    from chatbot.tui.chat_input import ChatInput

    times["imported"] = time.time()
    home = Path(tempfile.mkdtemp(prefix="semplan-start-bench-"))
    target = (
        RerunTarget(RerunMode.OFF)
        if rerun == "off"
        else RerunTarget(RerunMode.SAVE, home / "session.rrd")
    )
    backend = SimBackend(world_path=None, kb_path=home / "kb.sqlite", rerun=target)
    if hasattr(backend, "sim_output"):  # the child's prints: off this benchmark's output
        backend.sim_output = home / "sim.log"
    said_after_command: list[str] = []
    typed = False
    start = backend.start

    def watched_start(emit: Emit) -> None:
        def watch(event: SessionEvent) -> None:
            if isinstance(event, RobotSaid):
                if event.text == GREETING:
                    times.setdefault("ready", time.time())
                elif typed and not event.text.startswith("Recording to"):
                    said_after_command.append(event.text)
                    times.setdefault("answered", time.time())
            emit(event)

        start(watch)

    backend.start = watched_start  # type: ignore[method-assign]

    async def run() -> None:
        nonlocal typed
        app = make_app(backend)
        async with app.run_test(size=(100, 30)) as pilot:
            await pilot.pause()
            times["first_screen"] = time.time()
            chat_input = app.query_one(ChatInput)
            chat_input.value = COMMAND
            typed = True
            await pilot.press("enter")
            deadline = time.monotonic() + TIMEOUT_S
            while "answered" not in times or "ready" not in times:
                if time.monotonic() > deadline:
                    break
                await pilot.pause(0.02)

    asyncio.run(run())
    print(json.dumps({"times": times, "answer": said_after_command[:1]}))


def one_run(rerun: str) -> dict[str, Any]:
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    launched = time.time()
    done = subprocess.run(
        [sys.executable, __file__, "--child", "--rerun", rerun],
        capture_output=True,
        text=True,
        timeout=TIMEOUT_S + 60,
        env=env,
        cwd=ROOT,
    )
    lines = [line for line in done.stdout.splitlines() if line.startswith("{")]
    if done.returncode != 0 or not lines:
        raise SystemExit(f"the chat did not run: {done.stderr[-2000:]}")
    report = json.loads(lines[-1])
    seconds = {k: round(v - launched, 2) for k, v in report["times"].items()}
    return {"seconds_from_launch": seconds, "answer": report["answer"]}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--rerun", choices=("off", "save"), default="save")
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child(args.rerun)
        return 0
    runs = [one_run(args.rerun) for _ in range(args.runs)]
    medians = {
        phase: statistics.median(r["seconds_from_launch"][phase] for r in runs)
        for phase in PHASES
        if all(phase in r["seconds_from_launch"] for r in runs)
    }
    print(
        json.dumps(
            {
                "command": COMMAND,
                "rerun": args.rerun,
                "runs": runs,
                "median_s": medians,
                "target_answer_s": TARGET_S,
                "met": medians.get("answered", float("inf")) <= TARGET_S,
                "cpus": os.cpu_count(),
                "load_1min": round(os.getloadavg()[0], 2),
            },
            indent=2,
        )
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
