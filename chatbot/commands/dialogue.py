"""`semplan dialogue --jsonl`: whole conversations for scripts and tests, no simulator.

Each stdin line is a JSON array of user turns: one fresh conversation on the default
house (or --world). Each output line gives, per turn, the reply's kind (plan,
question, ack, cannot, cancelled, explain), its text and frames, and the task the
conversation ended with: the frames of the last plan not cancelled after it, and
the goal they stand for (null when there is none). Models load once; a bad line gets
its own line with the reason, and the batch goes on.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from typing import Any

from asp.goal_json import goal_to_json
from asp.goals import GoalError, make_goal
from asp.planner import Planner
from chatbot.commands.parse import ParseCommandError, add_reading_arguments, load_stanza
from chatbot.dialogue import Dialogue, Reply, ReplyKind
from chatbot.nlu.understand import Parser
from kb.safeload import DocumentError, load_json
from kb.store import KnowledgeBase
from kb.world import WorldError, WorldSpec, load_world

EXIT_OK, EXIT_BAD_INPUT = 0, 2

MAX_TURNS = 200
"""A conversation longer than this is a script gone wrong, not a test."""


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser(
        "dialogue",
        help="run conversations (JSON arrays of turns on stdin) and print each reply as JSON",
        description=(
            "Read one conversation a stdin line (a JSON array of user turns), run it on a"
            " fresh knowledge base of the world without the simulator, and print one JSON"
            " line per conversation: each reply's kind, text and frames, and the final task."
        ),
    )
    parser.add_argument(
        "--jsonl", action="store_true", help="one JSON line per conversation (the default)"
    )
    add_reading_arguments(parser)
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    try:
        world = load_world(args.world)
        parser = load_stanza(args)
    except (WorldError, ParseCommandError) as error:
        print(json.dumps({"error": str(error)}))
        return EXIT_BAD_INPUT
    for number, raw in enumerate(sys.stdin, start=1):
        print(json.dumps(conversation_line(raw, number, world, parser)), flush=True)
    return EXIT_OK


def conversation_line(raw: str, number: int, world: WorldSpec, parser: Parser) -> dict[str, Any]:
    """Return the JSON answer for one stdin line."""
    try:
        turns = _turns(load_json(raw, f"stdin line {number}"))
    except (DocumentError, ValueError) as error:
        return {"error": str(error), "turns": [], "task": None}
    return converse(turns, world, parser)


def converse(turns: list[str], world: WorldSpec, parser: Parser) -> dict[str, Any]:
    """Run one conversation on a fresh KB of ``world``; return its replies and task."""
    with KnowledgeBase.from_world(world) as kb:
        dialogue = Dialogue(kb, parser, Planner())
        replies: list[dict[str, Any]] = []
        task: dict[str, Any] | None = None
        for text in turns:
            began = time.perf_counter()
            reply = dialogue.handle(text)
            seconds = round(time.perf_counter() - began, 4)
            replies.append({**_reply_json(text, reply), "seconds": seconds})
            if reply.kind is ReplyKind.PLAN:
                task = _task_json(reply, kb)
            elif reply.kind is ReplyKind.CANCELLED:
                task = None
        return {"turns": replies, "task": task}


def _turns(data: Any) -> list[str]:
    if not isinstance(data, list) or not all(isinstance(t, str) for t in data):
        raise ValueError("a conversation is a JSON array of strings, one per user turn")
    if len(data) > MAX_TURNS:
        raise ValueError(f"a conversation has at most {MAX_TURNS} turns, not {len(data)}")
    return data


def _reply_json(text: str, reply: Reply) -> dict[str, Any]:
    return {
        "user": text,
        "kind": reply.kind.value,
        "text": reply.text,
        "frames": [frame.to_json() for frame in reply.frames],
    }


def _task_json(reply: Reply, kb: KnowledgeBase) -> dict[str, Any]:
    frames = [frame.to_json() for frame in reply.frames]
    try:
        goal: dict[str, Any] | None = goal_to_json(make_goal(reply.frames, kb.snapshot()))
    except GoalError:
        goal = None  # planned once, but the knowledge has moved on since: frames only
    return {"frames": frames, "goal": goal}
