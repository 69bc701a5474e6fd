"""How soon after launch does the chat answer a command typed at once?

Each run starts a fresh Python process that opens the real chat (chatbot.app over
chatbot.backend.SimBackend: stanza in its child process, dialogue, clingo, pybullet in
its child process) headless under App.run_test, with a temporary KB, in the order
`semplan chat` does it (the backend made and its models started, then Textual), and
types "bring me a coke" as soon as the first screen is up, as an impatient person
would. The child reports wall-clock times; this process measures from just before it
spawned the child, so interpreter start and imports count. The target is an answer
within 4 s of launch.

The machine may be shared: each run also gives the CPU seconds that the chat's
process and its children (parser, simulator) used, and the 1-minute load before it,
so a loaded run can be read back to an idle one. Python keeps its bytecode caches
(PYTHONDONTWRITEBYTECODE is dropped for the runs), as on a person's machine. Prints JSON.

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
    home = Path(tempfile.mkdtemp(prefix="semplan-start-bench-"))
    os.environ["XDG_STATE_HOME"] = str(home / "state")  # the children's log, no history
    from datetime import datetime

    from chatbot.cli import build_parser
    from chatbot.commands.chat import load_backend_factory, prepare_recording, resolve_options

    # as `semplan chat` (chatbot/commands/chat.py run_chat) up to the terminal
    rerun_option = "off" if rerun == "off" else f"save:{home / 'session.rrd'}"
    args = build_parser("chat").parse_args(
        ["chat", "--kb", str(home / "kb.sqlite"), "--rerun", rerun_option]
    )
    options = resolve_options(args, os.environ, datetime.now())
    prepare_recording(options.rerun)
    backend = load_backend_factory()(options)  # the models start loading here
    from chatbot.app import make_app  # then Textual
    from chatbot.backend import GREETING
    from chatbot.session import Emit, RobotSaid, SessionEvent
    from chatbot.tui.chat_input import ChatInput

    times["imported"] = time.time()
    said_after_command: list[str] = []
    typed = False
    start = backend.start

    def watched_start(emit: Emit) -> None:
        def watch(event: SessionEvent) -> None:
            if isinstance(event, RobotSaid):
                # greeting_for() puts the speaker's name in front ("Hi Jamie! I'm ready...")
                if event.text.endswith(GREETING):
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
            # the language models' child is named: its load is what the answer waits for
            parser = getattr(getattr(backend, "_parser", None), "_process", None)
            cpu.update(cpu_seconds({getattr(parser, "pid", None): "parser"}))

    cpu: dict[str, float] = {}
    asyncio.run(run())
    print(json.dumps({"times": times, "answer": said_after_command[:1], "cpu_s": cpu}))


def cpu_seconds(names: dict[int | None, str]) -> dict[str, float]:
    """Return the CPU seconds (user + system) so far of this process and each child.

    A child is keyed by its name in ``names`` where it has one, else by "comm:pid".
    """
    mine = os.times()
    seconds = {"chat": round(mine.user + mine.system, 2)}
    for pid in _children(os.getpid()):
        try:
            name = Path(f"/proc/{pid}/comm").read_text().strip()
            fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue  # ended meanwhile
        ticks = int(fields[11]) + int(fields[12])  # utime, stime
        seconds[names.get(pid, f"{name}:{pid}")] = round(ticks / os.sysconf("SC_CLK_TCK"), 2)
    return seconds


def _children(pid: int) -> list[int]:
    try:
        text = Path(f"/proc/{pid}/task/{pid}/children").read_text()
    except OSError:
        return []
    return [int(p) for p in text.split()]


def one_run(rerun: str) -> dict[str, Any]:
    # Python keeps its bytecode caches, as on a person's machine: a start that compiles
    # every module of the project from source is the first one after an edit only.
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    load = round(os.getloadavg()[0], 2)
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
    return {
        "seconds_from_launch": seconds,
        "answer": report["answer"],
        "cpu_s": report["cpu_s"],
        "load_1min_before": load,
    }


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
