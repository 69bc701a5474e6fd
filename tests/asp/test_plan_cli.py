"""`semplan plan` and `semplan export-pddl`: JSON out, clear errors, nothing written."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from chatbot.cli import main

BRING_COKE = '[{"action":"bring","object":"coke","source":"kitchen"}]'


def run_cli(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, dict[str, object]]:
    code = main(list(argv))
    out = capsys.readouterr().out
    return code, json.loads(out)


def test_plan_prints_the_plan_json_of_the_default_house(capsys: pytest.CaptureFixture[str]) -> None:
    code, data = run_cli(capsys, "plan", "--frames", BRING_COKE)
    assert code == 0
    assert data["status"] == "solved"
    assert data["steps"][0] == {
        "t": 1,
        "action": "moveIn",
        "args": ["kitchen", "study", "door_study_kitchen"],
    }


def test_frames_can_come_from_a_file(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    frames = tmp_path / "frames.json"
    frames.write_text(BRING_COKE)
    code, data = run_cli(capsys, "plan", "--frames", f"@{frames}")
    assert (code, data["status"]) == (0, "solved")


def test_an_unknown_word_exits_2_with_a_message(capsys: pytest.CaptureFixture[str]) -> None:
    code, data = run_cli(capsys, "plan", "--frames", '[{"action":"bring","object":"unicorn"}]')
    assert code == 2
    assert data["status"] == "error"
    assert "unicorn" in str(data["message"])


def test_bad_json_exits_2_with_a_message(capsys: pytest.CaptureFixture[str]) -> None:
    code, data = run_cli(capsys, "plan", "--frames", "[{")
    assert code == 2
    assert "not valid JSON" in str(data["message"])


def test_a_count_of_a_billion_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    count = {"attr": "number", "of": "coke", "value": 10**9}
    frames = json.dumps([{"action": "bring", "object": "coke", "modifiers": [count]}])
    code, data = run_cli(capsys, "plan", "--frames", frames)
    assert code == 2
    assert "at most" in str(data["message"])


def test_an_ambiguous_place_asks_which_one(capsys: pytest.CaptureFixture[str]) -> None:
    code, data = run_cli(
        capsys, "plan", "--frames", '[{"action":"put","object":"book1","goal":"table"}]'
    )
    assert data["status"] == "clarify"
    assert "kitchen_table" in data["candidates"]  # type: ignore[operator]


def test_text_without_a_parser_says_so(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    from chatbot.commands import plan

    monkeypatch.setattr(plan, "find_text_parser", lambda _world=None: None)
    code = plan.run(plan_args("bring me a coke"))
    assert code == 2
    assert "parser" in json.loads(capsys.readouterr().out)["message"]


def test_a_plugged_in_parser_turns_text_into_frames(capsys: pytest.CaptureFixture[str]) -> None:
    from chatbot.commands import plan
    from kb.frames import Command, frames_from_json

    code = plan.run(
        plan_args("bring me a coke"),
        frames_for_text=lambda _t: Command(frames_from_json(json.loads(BRING_COKE))),
    )
    assert code == 0
    assert json.loads(capsys.readouterr().out)["status"] == "solved"


def test_a_missing_knowledge_base_is_not_created(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    missing = tmp_path / "kb.sqlite"
    code, data = run_cli(capsys, "plan", "--kb", str(missing), "--frames", BRING_COKE)
    assert code == 2
    assert not missing.exists()


def test_planning_from_a_kb_leaves_it_unchanged(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    from kb.store import KnowledgeBase
    from kb.world import load_world

    path = tmp_path / "kb.sqlite"
    KnowledgeBase.from_world(load_world(), path).close()
    before = path.read_bytes()
    code, _ = run_cli(capsys, "plan", "--kb", str(path), "--frames", BRING_COKE)
    assert code == 0
    assert path.read_bytes() == before


def test_json_output_is_only_json_even_from_a_subprocess(tmp_path: Path) -> None:
    done = subprocess.run(
        [sys.executable, "-m", "chatbot.cli", "plan", "--frames", BRING_COKE],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert json.loads(done.stdout)["status"] == "solved"


def test_export_pddl_writes_domain_and_problem(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    code, data = run_cli(capsys, "export-pddl", "--frames", BRING_COKE, "--out", str(tmp_path))
    assert code == 0
    assert (tmp_path / "domain.pddl").read_text().startswith("(define (domain semplan)")
    assert "(:goal" in (tmp_path / "problem.pddl").read_text()


def fast_downward() -> Path | None:
    import importlib.util

    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or not spec.submodule_search_locations:
        return None
    script = Path(spec.submodule_search_locations[0]) / "downward" / "fast-downward.py"
    return script if script.is_file() else None


@pytest.mark.skipif(fast_downward() is None, reason="up-fast-downward is not installed")
def test_fast_downward_finds_a_plan_as_long_as_ours(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    _, ours = run_cli(capsys, "plan", "--frames", BRING_COKE)
    run_cli(capsys, "export-pddl", "--frames", BRING_COKE, "--out", str(tmp_path))
    done = subprocess.run(
        [
            sys.executable,
            str(fast_downward()),
            "domain.pddl",
            "problem.pddl",
            "--search",
            "astar(blind())",
        ],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert f"Plan length: {len(ours['steps'])} step(s)" in done.stdout  # type: ignore[arg-type]
    shutil.rmtree(tmp_path, ignore_errors=True)


def plan_args(text: str) -> object:
    import argparse

    return argparse.Namespace(
        text=text, frames=None, world=None, kb=None, time_limit=10.0, max_horizon=80, without=[],
        prove=False,
    )


def test_plan_json_says_whether_the_plan_is_proved_shortest(
    capsys: pytest.CaptureFixture[str],
) -> None:
    _, data = run_cli(capsys, "plan", "--frames", BRING_COKE)
    assert data["stats"]["proved_shortest"] is True  # type: ignore[index]


def test_plan_prove_proves_a_room_to_room_plan_shortest(
    capsys: pytest.CaptureFixture[str],
) -> None:
    three = json.dumps([
        {"action": "give", "object": "coke", "goal": "mary"},
        {"action": "give", "object": "apple", "goal": "james"},
        {"action": "bring", "object": "pepsi"},
    ])
    _, plain = run_cli(capsys, "plan", "--frames", three)
    _, proved = run_cli(capsys, "plan", "--prove", "--frames", three)
    assert plain["stats"]["room_travel"] and not plain["stats"]["proved_shortest"]  # type: ignore[index]
    assert proved["stats"]["proved_shortest"]  # type: ignore[index]
    assert len(proved["steps"]) == len(plain["steps"])  # type: ignore[arg-type]
