"""`semplan run`: execute a command with the simulated robot, headless, printing events.

Every executive event is one JSON line on stdout as it happens, then one line with the
outcome. Whatever pybullet and the parser print at C level goes to stderr, so stdout is
only JSON. Exit status: 0 when the goal was reached, 1 when the task failed, stopped
or timed out, 2 for bad input (a world, events file or command that cannot be used).
"""

from __future__ import annotations

import argparse
import importlib
import json
import sqlite3
import sys
import traceback
from pathlib import Path
from typing import Any, TextIO

from asp.run.events import ExecutiveEvent, Listener, Outcome
from chatbot.commands.common import (
    CommandError,
    c_stdout_to_stderr,
    json_stdout,
    load_events_file,
)
from kb.frames import Command, Frame, FrameError

EXIT_REACHED, EXIT_NOT_REACHED, EXIT_BAD_INPUT = 0, 1, 2



def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser(
        "run",
        help="execute a command with the simulated robot and print the events as JSON",
        description=(
            "Execute a command (text, or frames as JSON) with the simulated robot, headless;"
            " print every event as a JSON line, then the outcome."
        ),
    )
    parser.add_argument("text", nargs="?", help="the command in English (needs the parser)")
    parser.add_argument("--world", metavar="FILE", help="world file (default: the default house)")
    parser.add_argument(
        "--kb",
        metavar="PATH",
        help="use (and update) this knowledge base; seeded from the world if it is new",
    )
    parser.add_argument("--frames", metavar="JSON", help="frames as JSON text, or @FILE")
    parser.add_argument(
        "--events", metavar="FILE", help="scripted sim events: a YAML list (sim/script.py)"
    )
    parser.add_argument(
        "--rerun",
        metavar="MODE",
        default="off",
        help="save:PATH to record an .rrd file, spawn for a live viewer, off (default)",
    )
    form = parser.add_mutually_exclusive_group()
    form.add_argument("--json", action="store_true", help="JSON lines (the default)")
    form.add_argument(
        "--plain", action="store_true", help="print the events as short lines of text instead"
    )
    parser.add_argument(
        "--step-timeout", type=float, default=60.0, metavar="S", help="per-skill limit (60)"
    )
    parser.add_argument(
        "--task-timeout", type=float, default=300.0, metavar="S", help="whole-task limit (300)"
    )
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    out = json_stdout()
    try:
        with c_stdout_to_stderr():
            outcome = _execute(args, out)
    except CommandError as error:
        _print(out, {"outcome": error.status, "reason": str(error), **error.extra})
        return EXIT_NOT_REACHED if error.status == "failed" else EXIT_BAD_INPUT
    finally:
        out.close()
    return EXIT_REACHED if outcome.ok else EXIT_NOT_REACHED


def _execute(args: argparse.Namespace, out: TextIO) -> Outcome:
    from asp.planner import Planner
    from asp.run.executive import Executive
    from asp.run.task import Limits

    if args.step_timeout <= 0 or args.task_timeout <= 0:
        raise CommandError("--step-timeout and --task-timeout must be positive")
    world = _load_world(args.world)
    try:
        command: Command | None = _read_command(args, world.path)
    except CommandError as error:
        if args.frames is not None or not args.text or error.status != "clarify":
            raise
        command = None  # read below as the chat reads it, on the KB the task runs on
    script = load_events_file(args.events, world)
    listeners: list[Listener] = [_printer(out, text=args.plain)]
    recorder = _rerun_listener(args.rerun)
    kb = _open_kb(args.kb, world)
    try:
        _check_kb_world(kb, world, args.kb)
        if command is None:
            from chatbot.commands.chat_reading import frames_read_as_chat

            frames = frames_read_as_chat(args.text, kb, Planner())
        else:
            frames = _meet_strangers(kb, command)
        robot = _start_robot(world, script, recorder)
    except CommandError:
        kb.close()
        raise
    if recorder is not None:
        listeners.append(recorder)
        recorder.recorder.log_house(robot.house_scene)
        if args.text:
            recorder.recorder.log_person(args.text)  # the dialogue in the recording
    try:
        limits = Limits(step_timeout_s=args.step_timeout, task_timeout_s=args.task_timeout)
        robot_now = _wake_up(kb, world, robot)
        executive = Executive(kb, robot_now, Planner(), listeners, limits)
        try:
            outcome = executive.run(frames)
        except Exception as error:  # a bug: the traceback goes to stderr, JSON to stdout
            traceback.print_exc(file=sys.stderr)
            raise CommandError(f"internal error: {error}", status="failed") from None
    finally:
        robot.close()
        kb.close()
        if recorder is not None:
            recorder.close()
    if args.plain:
        _say(out, f"[{outcome.status.value}] {outcome.reason}")
    else:
        _print(out, outcome.to_json())
    return outcome


# -- inputs ---------------------------------------------------------------------------


def _load_world(path: str | None) -> Any:
    from kb.world import WorldError, load_world

    try:
        return load_world(path)
    except WorldError as error:
        raise CommandError(str(error)) from None


def _read_command(args: argparse.Namespace, world_path: Path | None) -> Command:
    from chatbot.commands.plan import read_command

    if args.frames is None and args.text:
        return _frames_for_text(args.text, args.world)
    try:
        return read_command(args)
    except FrameError as error:
        raise CommandError(str(error)) from None


def _meet_strangers(kb: Any, command: Command) -> tuple[Frame, ...]:
    """Return the command's frames, its strangers and new kinds known to the KB."""
    if not command.strangers and not command.new_kinds:
        return command.frames  # nothing to learn: the parser's modules need not load
    from chatbot.nlu.teach import welcome_newcomers

    return welcome_newcomers(kb, command.frames, command.strangers, command.new_kinds)


def _frames_for_text(text: str, world: str | None) -> Command:
    try:
        nlu = importlib.import_module("chatbot.nlu")
        frames_for_text = nlu.frames_for_text
    except (ImportError, AttributeError):
        raise CommandError("the English parser is not available: give --frames JSON") from None
    try:
        command: Command = frames_for_text(text, world)
    except FrameError as error:
        # The parser's question or error: a headless run cannot answer it.
        raise CommandError(str(error), status="clarify") from None
    return command



def _open_kb(path: str | None, world: Any) -> Any:
    from kb.store import KnowledgeBase, KnowledgeBaseError

    try:
        if path is None:
            return KnowledgeBase.from_world(world)
        # Held for the whole task: a second run on this KB waits, then is told who holds it.
        kb = KnowledgeBase(path, exclusive=True)
        if kb.world_name is None:
            kb.reset(world)
        return kb
    except (KnowledgeBaseError, sqlite3.Error, OSError) as error:
        raise CommandError(str(error)) from None


def _wake_up(kb: Any, world: Any, robot: Any) -> Any:
    """Believe the robot's start (the simulator's truth: it builds the world file's
    house each run); return the robot with its clock going on from the KB's."""
    from kb.resume import ContinuedClock, wake_up
    from kb.store import KnowledgeBaseError

    try:
        wake_up(kb, world.truth.robot)
        return ContinuedClock(robot, kb.now)
    except (KnowledgeBaseError, sqlite3.Error) as error:
        raise CommandError(f"the knowledge base {kb.path} cannot be updated: {error}") from None


def _check_kb_world(kb: Any, world: Any, path: str | None) -> None:
    """Refuse a KB of another house: the robot would plan in one house and act in another."""
    if kb.world_name != world.name:
        raise CommandError(
            f"the knowledge base {path} is of the world {kb.world_name!r}, not of"
            f" {world.name!r}: give --world with that world's file, or start afresh"
            f" with `semplan kb reset --kb {path} --world FILE`"
        )


def _start_robot(world: Any, script: Any, recorder: Any) -> Any:
    from sim.layout import SimError
    from sim.robot import SimRobot

    sink = recorder.recorder.log_frame if recorder is not None else None
    try:
        return SimRobot(world, script, frame_sink=sink)
    except SimError as error:
        raise CommandError(f"the simulator cannot build this world: {error}") from None


def _rerun_listener(mode: str) -> Any:
    """Return a rerun ExecutiveRecorder for save:PATH or spawn, None for off.

    Raise CommandError for a bad mode; rerun missing is said on stderr and the run goes on.
    """
    if mode == "off":
        return None
    if mode != "spawn" and not mode.startswith("save:"):
        raise CommandError(f"--rerun is save:PATH, spawn or off, not {mode!r}")
    try:
        telemetry = importlib.import_module("chatbot.telemetry")
    except ImportError as error:
        print(f"semplan run: rerun recording is not available ({error})", file=sys.stderr)
        return None
    try:
        return telemetry.executive_listener(mode)
    except telemetry.RecorderError as error:
        raise CommandError(str(error)) from None


# -- output ---------------------------------------------------------------------------




def _print(out: TextIO, data: dict[str, Any]) -> None:
    out.write(json.dumps(data) + "\n")
    out.flush()


def _say(out: TextIO, text: str) -> None:
    out.write(text + "\n")
    out.flush()


def _printer(out: TextIO, text: bool) -> Listener:
    def listen(event: ExecutiveEvent) -> None:
        if text:
            _say(out, _sentence(event))
        else:
            _print(out, event.to_json())

    return listen


def _sentence(event: ExecutiveEvent) -> str:
    """Return one short line for a person reading along (--plain)."""
    data = event.to_json()
    kind = data["event"]
    if kind in ("planned", "replanned"):
        steps = "; ".join(s["text"] for s in data["plan"]) or "nothing left to do"
        why = f" ({data['reason']})" if kind == "replanned" else ""
        return f"[{kind}]{why} {steps}"
    if kind == "assumed":
        return f"[assumed] {data['fact']} ({data['source']})"
    if kind == "opportunity":
        taken = "taken" if data["adopted"] else "not better"
        return f"[opportunity] {data['thing']} instead of {data['instead_of']}: {taken}"
    step = data.get("step")
    what = step["text"] if isinstance(step, dict) and kind != "conflict" else ""
    reason = data.get("reason", "")
    return " ".join(p for p in (f"[{kind}]", what, str(reason)) if p)
