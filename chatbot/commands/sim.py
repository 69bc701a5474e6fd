"""`semplan sim`: build a world's house in the simulator, run a tour or given skills.

For users who want to see their world before they talk to it: the robot visits every
room and every placement (or runs the steps given with --skills), it prints what
happened and what it saw, and --save writes the rerun recording (house, robot path,
camera, detections). Exit status: 0 when every step succeeded, 1 when some did not,
2 for bad input (a world, events file or skills text that cannot be used).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from typing import Any

from chatbot.commands.common import (
    CommandError,
    c_stdout_to_stderr,
    json_stdout,
    load_events_file,
)
from kb.robot import Detection, Observation, SkillOutcome
from kb.world import WorldError, load_world

EXIT_OK, EXIT_SOME_FAILED, EXIT_BAD_INPUT = 0, 1, 2



def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser(
        "sim",
        help="build a world in the simulator and run a tour (or given skills)",
        description=(
            "Build the house of a world file in the simulator, run a short tour (every room,"
            " every placement) or the skills given, print what happened and what the robot"
            " saw, and optionally save the rerun recording."
        ),
    )
    parser.add_argument("--world", metavar="FILE", help="world file (default: the default house)")
    what = parser.add_mutually_exclusive_group()
    what.add_argument("--tour", action="store_true", help="visit every room (the default)")
    what.add_argument(
        "--skills",
        metavar="STEPS",
        help='steps to run, e.g. "moveIn(kitchen,study,door_study_kitchen); '
        'moveTo(kitchen_table,kitchen); findObj(cup1,kitchen_table)"',
    )
    parser.add_argument(
        "--events", metavar="FILE", help="scripted sim events: a YAML list (sim/script.py)"
    )
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--save", metavar="FILE.rrd", help="save the rerun recording to a file")
    where.add_argument(
        "--rerun", metavar="MODE", default="off", help="save:PATH, spawn (a live viewer) or off"
    )
    parser.add_argument("--json", action="store_true", help="print one JSON document")
    parser.add_argument(
        "--step-timeout", type=float, default=120.0, metavar="S", help="per-skill sim seconds"
    )
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    out = json_stdout()
    try:
        with c_stdout_to_stderr():
            report = _simulate(args)
    except CommandError as error:
        if args.json:
            out.write(json.dumps({"ok": False, "error": str(error)}) + "\n")
        else:
            print(f"semplan sim: {error}", file=sys.stderr)
        out.close()
        return EXIT_BAD_INPUT
    out.write(json.dumps(report) + "\n" if args.json else _text(report))
    out.close()
    return EXIT_OK if report["ok"] else EXIT_SOME_FAILED


def _simulate(args: argparse.Namespace) -> dict[str, Any]:
    from chatbot.telemetry import RecorderError, open_recorder
    from sim.layout import SimError
    from sim.robot import SimRobot
    from sim.script import ScriptError
    from sim.tour import parse_steps, tour

    if args.step_timeout <= 0:
        raise CommandError("--step-timeout must be positive")
    try:
        world = load_world(args.world)
    except WorldError as error:
        raise CommandError(str(error)) from None
    try:
        script = load_events_file(args.events, world)
        steps = parse_steps(args.skills) if args.skills else tour(world)
    except (ScriptError, SimError) as error:
        raise CommandError(str(error)) from None
    mode = f"save:{args.save}" if args.save else args.rerun
    try:
        recorder = open_recorder(mode)
    except RecorderError as error:
        raise CommandError(str(error)) from None
    started = time.perf_counter()
    try:
        robot = SimRobot(world, script, frame_sink=None if recorder is None else recorder.log_frame)
    except SimError as error:
        if recorder is not None:
            recorder.close()
        raise CommandError(f"the simulator cannot build this world: {error}") from None
    results = []
    sim_time = 0.0
    try:
        if recorder is not None:
            recorder.log_house(robot.house_scene)
        for step in steps:
            outcome = robot.execute(step, args.step_timeout)
            robot.observe()  # the outcome carries the same observations
            sim_time += outcome.duration_s
            if recorder is not None:
                recorder.log_outcome(outcome)
            results.append(_outcome_json(outcome))
    finally:
        robot.close()
        if recorder is not None:
            recorder.close()
    return {
        "world": world.name,
        "ok": all(r["status"] == "succeeded" for r in results),
        "steps": results,
        "sim_time_s": round(sim_time, 2),
        "wall_s": round(time.perf_counter() - started, 2),
        "recording": args.save or (mode[5:] if mode.startswith("save:") else None),
    }



def _outcome_json(outcome: SkillOutcome) -> dict[str, Any]:
    last: Observation | None = outcome.observations[-1] if outcome.observations else None
    return {
        "action": outcome.step.action,
        "args": list(outcome.step.args),
        "status": outcome.status.value,
        "reason": outcome.reason,
        "duration_s": round(outcome.duration_s, 2),
        "robot": None if last is None else {"room": last.robot_room, "near": last.robot_near},
        "detections": [] if last is None else [_detection_json(d) for d in last.detections],
        "searched": [] if last is None else list(last.searched),
    }


def _detection_json(d: Detection) -> dict[str, Any]:
    return {
        "label": d.label,
        "type": d.type,
        "room": d.room,
        "on": d.on,
        "near": d.near,
        "held_by": d.held_by,
        "size": d.size,
        "colour": d.colour,
        "position": [round(v, 3) for v in d.position],
    }


def _text(report: dict[str, Any]) -> str:
    lines = [f"world {report['world']}:"]
    for number, step in enumerate(report["steps"], start=1):
        call = f"{step['action']}({', '.join(step['args'])})"
        lines.append(
            f"{number:3}. {call}: {step['status']} - {step['reason']} ({step['duration_s']} s)"
        )
        seen = [_seen(d) for d in step["detections"]]
        if seen:
            lines.append(f"     saw {', '.join(seen)}")
        if step["searched"]:
            lines.append(f"     searched {', '.join(step['searched'])}")
    lines.append(
        f"{len(report['steps'])} steps, {report['sim_time_s']} s simulated in {report['wall_s']} s"
    )
    if report["recording"]:
        lines.append(f"recording saved to {report['recording']}")
    return "\n".join(lines) + "\n"


def _seen(d: dict[str, Any]) -> str:
    words = " ".join(w for w in (d["size"], d["colour"], d["label"]) if w)
    where = d["on"] or d["near"] or d["room"]
    held = f" held by {d['held_by']}" if d["held_by"] else ""
    return f"{words} ({where}{held})"


