"""`semplan plan`: plan for a command given as frames (or text), print the plan JSON.

By default the plan is made from a fresh in-memory KB seeded from the world file, so
the command is pure; with --kb it reads that store (and never writes to it). Text the
command reader cannot plan is read as the chat reads it (chat_reading.py), on an
in-memory copy of that KB.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import json
import sqlite3
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from asp.actions import ACTIONS, ActionModelError, select_actions
from asp.goals import GoalError
from asp.initial_state import Problem
from asp.planner import Planner
from asp.request import plan_problem
from asp.result import PlanResult
from chatbot.commands.common import CommandError
from kb.facts import FactError
from kb.frames import Command, Frame, FrameError, frames_from_json
from kb.safeload import DocumentError, load_json, read_document
from kb.snapshot import KnowledgeSnapshot, with_kinds, with_strangers

FramesForText = Callable[[str], Command]

EXIT_SOLVED, EXIT_NOT_SOLVED, EXIT_BAD_INPUT = 0, 1, 2



def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser(
        "plan",
        help="plan for a command and print the plan as JSON",
        description=(
            "Plan for a command (frames as JSON, or text) and print the plan JSON. Text the"
            " command reader cannot plan is read as the chat reads a line (on a copy of the"
            " KB: nothing is written)."
        ),
    )
    parser.add_argument("text", nargs="?", help="the command in English (needs the parser)")
    parser.add_argument(
        "--jsonl",
        action="store_true",
        help="read one command a line from stdin; print one plan JSON a line (with its "
        "text, frames and goal); the models load once",
    )
    add_input_arguments(parser)
    parser.add_argument(
        "--time-limit",
        type=float,
        default=10.0,
        metavar="S",
        help="give up after S seconds (default 10)",
    )
    parser.add_argument(
        "--max-horizon",
        type=int,
        default=80,
        metavar="N",
        help="longest plan to look for (default 80)",
    )
    parser.add_argument(
        "--prove",
        action="store_true",
        help="when the plan is made room to room (10 rooms or 3 deliveries or more), also "
        "search door by door for a shorter one within the time limit "
        "(stats.proved_shortest says whether none exists)",
    )
    parser.add_argument(
        "--without",
        action="append",
        default=[],
        metavar="ACTION",
        choices=sorted(ACTIONS),
        help="plan as if the robot lacked ACTION",
    )
    parser.set_defaults(run=run)


def add_input_arguments(parser: argparse.ArgumentParser) -> None:
    """Add --world, --kb and --frames (shared with export-pddl)."""
    parser.add_argument("--world", metavar="FILE", help="world file (default: the default house)")
    parser.add_argument("--kb", metavar="PATH", help="plan from this knowledge base instead")
    parser.add_argument("--frames", metavar="JSON", help="frames as JSON text, or @FILE")


def run(args: argparse.Namespace, frames_for_text: FramesForText | None = None) -> int:
    try:
        jsonl = getattr(args, "jsonl", False)
        if jsonl and (args.text or args.frames):
            raise CommandError("--jsonl reads commands from stdin: give no TEXT or --frames")
        if args.time_limit <= 0 or args.max_horizon < 0:
            raise CommandError("--time-limit must be positive and --max-horizon at least 0")
        names = [name for name in ACTIONS if name not in args.without]
        planner = Planner(
            select_actions(names),
            time_limit_s=args.time_limit,
            max_horizon=args.max_horizon,
            prove=args.prove,
        )
        snapshot = read_snapshot(args)
        if jsonl:
            from chatbot.commands.plan_lines import run_lines

            parser = frames_for_text or find_text_parser(args.world)
            return run_lines(args, planner, snapshot, parser, as_chat=frames_for_text is None)
        text_parser = None if args.frames is not None else (
            frames_for_text or find_text_parser(args.world)
        )
        as_chat = frames_for_text is None and text_parser is not None
        _, _, result = plan_read(
            lambda: read_command(args, text_parser), args.text, args, snapshot, planner, as_chat
        )
    except CommandError as error:
        return print_error(str(error), error.status, **error.extra)
    except GoalError as error:
        if error.candidates:
            return print_error(str(error), "clarify", candidates=list(error.candidates))
        return print_error(str(error))
    except (FrameError, FactError, ActionModelError) as error:
        return print_error(str(error))
    print(json.dumps(result.to_json()))
    return EXIT_SOLVED if result.solved else EXIT_NOT_SOLVED


def print_error(message: str, status: str = "error", **extra: Any) -> int:
    """Print the plan JSON of a request that could not be planned; return the exit code."""
    data = {"status": status, "steps": [], "assumptions": [], "stats": {}, "message": message}
    print(json.dumps({**data, **extra}))
    return EXIT_BAD_INPUT


def plan_read(
    read: Callable[[], Command],
    text: str | None,
    args: argparse.Namespace,
    snapshot: KnowledgeSnapshot,
    planner: Planner,
    as_chat: bool,
) -> tuple[tuple[Frame, ...], Problem, PlanResult]:
    """Return the frames ``read`` gives, the problem they stand for and its plan;
    with ``as_chat``, ``text`` the reader could not plan (its error, its question, or a
    goal that asks which) is read as the chat reads it (chat_reading.py) and planned."""
    try:
        frames, known = with_newcomers(read(), snapshot)
        return (frames, *plan_problem(frames, known, planner))
    except (CommandError, GoalError) as error:
        if not as_chat or not text or _status_of(error) not in ("error", "clarify"):
            raise
    frames, known = read_as_chat(text, args, planner)
    return (frames, *plan_problem(frames, known, planner))


def _status_of(error: CommandError | GoalError) -> str:
    """Return how a reading failed: a goal's question ("which table?") may be the
    reader's; its refusal is the goal's own."""
    if isinstance(error, CommandError):
        return error.status
    return "clarify" if error.candidates else "refused"


def read_as_chat(
    text: str, args: argparse.Namespace, planner: Planner
) -> tuple[tuple[Frame, ...], KnowledgeSnapshot]:
    """Return the frames the chat plans for ``text`` and the scratch KB's snapshot
    after it (what the line told, who it named); its reply as a CommandError."""
    from chatbot.commands.chat_reading import frames_read_as_chat

    with scratch_kb(args) as kb:
        return frames_read_as_chat(text, kb, planner), kb.snapshot()


def with_newcomers(
    command: Command, snapshot: KnowledgeSnapshot
) -> tuple[tuple[Frame, ...], KnowledgeSnapshot]:
    """Return the command's frames and the snapshot with its strangers as people of the
    house and its new kinds as kinds of objects (in memory: planning writes nothing),
    the frames naming the strangers by their ids."""
    snapshot = with_kinds(snapshot, command.new_kinds)
    if not command.strangers:
        return command.frames, snapshot
    from chatbot.nlu.rewrite import rename

    snapshot, ids = with_strangers(snapshot, command.strangers)
    frames = command.frames
    for name, entity_id in ids.items():
        frames = rename(frames, name, entity_id)
    return frames, snapshot


def read_frames(
    args: argparse.Namespace, frames_for_text: FramesForText | None = None
) -> tuple[Frame, ...]:
    """Return the frames of --frames, or of TEXT through the parser (strangers named
    stay unknown names: see read_command)."""
    return read_command(args, frames_for_text).frames


def read_command(
    args: argparse.Namespace, frames_for_text: FramesForText | None = None
) -> Command:
    """Return the command of --frames, or of TEXT through the parser."""
    if args.frames is not None and getattr(args, "text", None):
        raise CommandError("give either TEXT or --frames, not both")
    if args.frames is None:
        text = getattr(args, "text", None)
        if not text:
            raise CommandError("give the command as --frames JSON (or as TEXT)")
        return frames_of_text(text, frames_for_text or find_text_parser(args.world))
    named = args.frames[1:] if args.frames.startswith("@") else None
    try:
        # Size and nesting are checked before json.loads, which recurses per level.
        source = args.frames if named is None else read_document(named)
        data = load_json(source, "--frames" if named is None else named)
    except DocumentError as error:
        raise CommandError(str(error)) from None
    return Command(frames_from_json(data))


def frames_of_text(text: str, parser: FramesForText | None) -> Command:
    """Return the parser's frames for ``text``; its question or error as a CommandError."""
    if parser is None:
        raise CommandError("the English parser is not available yet: give --frames JSON")
    try:
        # What the parser's libraries print must not mix with the JSON on stdout.
        with contextlib.redirect_stdout(sys.stderr):
            return parser(text)
    except FrameError as error:
        # The parser raises FrameError both for its questions and for its errors.
        message = str(error)
        status = "clarify" if message.rstrip().endswith("?") else "error"
        raise CommandError(message, status=status) from None


def find_text_parser(world: str | None = None) -> FramesForText | None:
    """Return chatbot.nlu's frames_for_text for ``world``, or None if there is none."""
    try:
        module = importlib.import_module("chatbot.nlu")
    except ImportError:
        return None
    parser = getattr(module, "frames_for_text", None)
    if not callable(parser):
        return None
    return lambda text: parser(text, world)


def scratch_kb(args: argparse.Namespace) -> Any:
    """Return a KB in memory to read a line on: the world's, or a copy of --kb (which
    is never written)."""
    from kb.store import Access, KnowledgeBase, KnowledgeBaseError
    from kb.world import WorldError, load_world

    try:
        if args.kb is None:
            return KnowledgeBase.from_world(load_world(args.world))
        with KnowledgeBase(args.kb, access=Access.READ) as kb:
            return kb.in_memory_copy()
    except (WorldError, KnowledgeBaseError, sqlite3.Error, OSError) as error:
        raise CommandError(str(error)) from None


def read_snapshot(args: argparse.Namespace) -> KnowledgeSnapshot:
    """Return the snapshot to plan from: --kb if given, else a fresh KB of the world."""
    from kb.store import Access, KnowledgeBase, KnowledgeBaseError
    from kb.world import WorldError, load_world

    try:
        if args.kb is not None:
            if args.world is not None:
                raise CommandError("give either --world or --kb, not both")
            if not Path(args.kb).is_file():
                raise CommandError(f"there is no knowledge base at {args.kb}")
            # Read only: a plan never writes the KB, and may read it while a task runs.
            with KnowledgeBase(args.kb, access=Access.READ) as kb:
                return kb.snapshot()
        with KnowledgeBase.from_world(load_world(args.world)) as kb:
            return kb.snapshot()
    except (WorldError, KnowledgeBaseError, sqlite3.Error, OSError) as error:
        raise CommandError(str(error)) from None
