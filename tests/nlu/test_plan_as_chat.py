"""`semplan plan` and `semplan run` read a line the understander cannot plan as the
chat reads it (chatbot/commands/chat_reading.py), on a KB of their own."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pytest

from asp.planner import Planner
from chatbot.commands.chat_reading import frames_read_as_chat
from chatbot.commands.common import CommandError
from chatbot.commands.plan import run
from kb.frames import Action
from kb.store import KnowledgeBase
from kb.world import load_world


def _plan_args(text: str, kb: str | None = None) -> argparse.Namespace:
    return argparse.Namespace(
        text=text, frames=None, jsonl=False, world=None, kb=kb,
        time_limit=10.0, max_horizon=80, prove=False, without=[],
    )


def test_a_request_beside_a_remark_is_read_as_the_chat_reads_it() -> None:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        frames = frames_read_as_chat("Would you mind terribly taking Mary her book? Much obliged.",
                                     kb, Planner())
    assert [(f.action, f.goal) for f in frames] == [(Action.BRING, "mary")]


def test_a_line_that_asks_nothing_is_no_plan_and_says_what_the_chat_says() -> None:
    with KnowledgeBase.from_world(load_world(None)) as kb, pytest.raises(CommandError) as raised:
        frames_read_as_chat("Mary is in the kitchen", kb, Planner())
    assert raised.value.status == "error" and "Mary is in the kitchen" in str(raised.value)


def test_plan_text_plans_what_only_the_chat_reads(capsys: pytest.CaptureFixture[str]) -> None:
    code = run(_plan_args("could you grab me a coke, think there's some in the fridge"))
    out = json.loads(capsys.readouterr().out)
    assert code == 0 and out["status"] == "solved"


def test_plan_on_a_kb_reads_the_line_on_a_copy_and_never_writes_the_kb(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "kb.sqlite"
    with KnowledgeBase.from_world(load_world(None), path) as kb:
        before = kb.snapshot()
    line = "ugh my back is killing me and the pepsi is in the fridge, can u bring it"
    code = run(_plan_args(line, str(path)))
    out = json.loads(capsys.readouterr().out)
    finds = [step["args"] for step in out["steps"] if step["action"] == "findObj"]
    assert code == 0 and finds[0][1] == "fridge"  # what the line told, on the copy
    with KnowledgeBase(path) as kb:
        assert kb.snapshot().assumptions == before.assumptions
