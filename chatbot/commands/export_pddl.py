"""`semplan export-pddl`: write the planning domain and problem of a command as PDDL."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from asp.actions import ActionModelError
from asp.goals import GoalError, make_goal
from asp.initial_state import build_problem
from asp.pddl import PddlError, domain_pddl, problem_pddl
from chatbot.commands.common import CommandError
from chatbot.commands.plan import (
    EXIT_BAD_INPUT,
    add_input_arguments,
    read_command,
    read_snapshot,
    with_newcomers,
)
from kb.facts import FactError
from kb.frames import FrameError


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser(
        "export-pddl",
        help="write the domain and problem of a command as PDDL",
        description="Write domain.pddl and problem.pddl for a command, for other planners.",
    )
    parser.add_argument("text", nargs="?", help="the command in English (needs the parser)")
    add_input_arguments(parser)
    parser.add_argument("--out", metavar="DIR", required=True, help="folder to write into")
    parser.add_argument(
        "--everything",
        action="store_true",
        help="put every object and person in the problem, not only those the goal needs",
    )
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    try:
        frames, snapshot = with_newcomers(read_command(args), read_snapshot(args))
        problem = build_problem(make_goal(frames, snapshot), snapshot, everything=args.everything)
        domain, task = domain_pddl(), problem_pddl(problem)
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        (out / "domain.pddl").write_text(domain, encoding="utf-8")
        (out / "problem.pddl").write_text(task, encoding="utf-8")
    except (CommandError, GoalError, FrameError, FactError, ActionModelError, PddlError) as error:
        print(json.dumps({"status": "error", "message": str(error)}))
        return EXIT_BAD_INPUT
    except OSError as error:
        print(json.dumps({"status": "error", "message": f"cannot write {args.out}: {error}"}))
        return EXIT_BAD_INPUT
    written = [str(out / "domain.pddl"), str(out / "problem.pddl")]
    print(json.dumps({"status": "written", "files": written, "objects": len(problem.ids())}))
    return 0
