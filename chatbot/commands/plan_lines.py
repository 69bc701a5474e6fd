"""`semplan plan --jsonl`: one command a stdin line, one plan JSON a line.

The models load once and the knowledge is read once, so a batch of commands costs a
parse and a plan each. Each output line is the JSON `semplan plan "<text>"` prints,
with the text, the frames it planned and the goal they stood for; a line that cannot
be planned gets its own line with the reason, and the batch goes on.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Iterator
from functools import partial
from typing import Any

from asp.goal_json import goal_to_json
from asp.goals import GoalError
from asp.planner import Planner
from asp.request import met_from, passed_at
from chatbot.commands.common import CommandError
from kb.facts import FactError
from kb.frames import FrameError
from kb.snapshot import KnowledgeSnapshot


def run_lines(
    args: argparse.Namespace,
    planner: Planner,
    snapshot: KnowledgeSnapshot,
    frames_for_text: Any,
    as_chat: bool = False,
) -> int:
    """Plan every stdin line; return 0 (each line says its own outcome). ``as_chat``:
    a line the reader cannot plan is read again as the chat reads it."""
    from chatbot.commands.plan import frames_of_text, plan_read

    as_chat = as_chat and frames_for_text is not None
    for text in _lines():
        try:
            frames, problem, result = plan_read(
                partial(frames_of_text, text, frames_for_text), text, args, snapshot, planner,
                as_chat,
            )
        except CommandError as error:
            _print(_failure(text, str(error), error.status))
            continue
        except GoalError as error:
            status = "clarify" if error.candidates else "error"
            _print(_failure(text, str(error), status, candidates=list(error.candidates)))
            continue
        except (FrameError, FactError) as error:
            _print(_failure(text, str(error), "error"))
            continue
        line = {"text": text, **result.to_json()}
        line["frames"] = [frame.to_json() for frame in frames]
        line["goal"] = goal_to_json(
            problem.goal, met_from(problem, result.steps), passed_at(problem, result.steps)
        )
        _print(line)
    return 0


def _failure(text: str, message: str, status: str, **extra: Any) -> dict[str, Any]:
    data = {"text": text, "status": status, "steps": [], "assumptions": [], "stats": {}}
    return {**data, "message": message, "frames": [], "goal": None, **extra}


def _lines() -> Iterator[str]:
    for raw in sys.stdin:
        yield raw.rstrip("\n")


def _print(data: dict[str, Any]) -> None:
    print(json.dumps(data), flush=True)
