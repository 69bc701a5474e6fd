"""`semplan plan --jsonl`: one plan JSON a line, with its text, frames and goal."""

from __future__ import annotations

import argparse
import io
import json

import pytest

from chatbot.commands.plan import run
from kb.frames import Action, Attr, Command, Frame, FrameError, Modifier

TWO = Modifier(Attr.NUMBER, "apple", 2)
FRAMES = {
    "two apples for mary": (Frame(Action.GIVE, object="apple", goal="mary", modifiers=(TWO,)),),
    "bring me a unicorn": (Frame(Action.BRING, object="unicorn"),),
    "a coke for peter": (Frame(Action.BRING, object="coke", goal="peter"),),
}


def fake_parser(text: str) -> Command:
    if text not in FRAMES:
        raise FrameError(f"What should I do with '{text}'?")
    return Command(FRAMES[text], ("peter",) if "peter" in text else ())


def plan_lines(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], *lines: str
) -> tuple[int, list[dict[str, object]]]:
    monkeypatch.setattr("sys.stdin", io.StringIO("".join(f"{line}\n" for line in lines)))
    args = argparse.Namespace(
        text=None, frames=None, jsonl=True, world=None, kb=None,
        time_limit=10.0, max_horizon=80, prove=False, without=[],
    )
    code = run(args, fake_parser)
    return code, [json.loads(line) for line in capsys.readouterr().out.splitlines()]


def test_each_line_gets_its_plan_with_the_goal_it_stood_for(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    code, [line] = plan_lines(monkeypatch, capsys, "two apples for mary")
    assert code == 0
    assert line["status"] == "solved" and line["text"] == "two apples for mary"
    assert line["frames"][0]["object"] == "apple"  # type: ignore[index]
    assert line["goal"] == {
        "conditions": [{
            "pred": "isHeld",
            "thing": {"type": "apple", "count": 2, "entity": None, "qualities": {}},
            "target": "mary",
            "met_from_step": len(line["steps"]),  # type: ignore[arg-type]
        }]
    }


def test_a_bad_line_gets_its_own_answer_and_the_batch_goes_on(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    _, lines = plan_lines(
        monkeypatch, capsys, "hmm blorp", "bring me a unicorn", "two apples for mary"
    )
    assert [line["status"] for line in lines] == ["clarify", "error", "solved"]
    assert "unicorn" in str(lines[1]["message"])


def test_a_stranger_the_command_names_is_looked_for_not_unknown(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    code, [line] = plan_lines(monkeypatch, capsys, "a coke for peter")
    assert line["status"] == "solved"
    steps = line["steps"]
    assert any(s["action"] == "findPerson" and s["args"][0] == "peter" for s in steps)  # type: ignore[index,union-attr]
