"""`semplan run --kb K` leaves K fit for the next run: after a run, and after a kill."""

from __future__ import annotations

import contextlib
import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from exec_worlds import HOUSE

from chatbot.cli import main

COKE = "    - {id: coke1, type: coke, on: cupboard, colour: red, size: small}"
BRING_COKE = json.dumps([{"action": "bring", "object": "coke", "goal": "speaker"}])
GO_TO_DINING_ROOM = json.dumps([{"action": "move", "goal": "dining_room"}])
PUT_COKE_ON_TABLE = json.dumps([{"action": "put", "object": "coke", "goal": "dining_table"}])


def world_file(tmp_path: Path) -> Path:
    path = tmp_path / "row.yaml"
    text = HOUSE.replace("TRUTH", COKE).replace("KNOWN", "    []").replace("DOORS", "")
    path.write_text(text, encoding="utf-8")
    return path


def outcome(text: str) -> object:
    return json.loads(text.strip().splitlines()[-1]).get("outcome")


def run(capfd: pytest.CaptureFixture[str], world: Path, kb: Path, frames: str) -> object:
    status = main(["run", "--world", str(world), "--kb", str(kb), "--frames", frames])
    out = capfd.readouterr().out
    return status, outcome(out)


def test_a_second_run_on_the_kb_reaches_its_goal_after_one_that_moved_the_robot(
    capfd: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    pytest.importorskip("sim.robot")
    world, kb = world_file(tmp_path), tmp_path / "kb.sqlite"
    assert run(capfd, world, kb, GO_TO_DINING_ROOM) == (0, "reached")
    assert run(capfd, world, kb, BRING_COKE) == (0, "reached")


def test_a_kb_of_another_world_is_refused_naming_both(
    capfd: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    pytest.importorskip("sim.robot")
    kb = tmp_path / "kb.sqlite"
    assert main(["kb", "show", "--kb", str(kb)]) == 0  # seeded from the default house
    capfd.readouterr()
    status = main(
        ["run", "--world", str(world_file(tmp_path)), "--kb", str(kb), "--frames", BRING_COKE]
    )
    reason = json.loads(capfd.readouterr().out.strip().splitlines()[-1])["reason"]
    assert status == 2 and "default_house" in reason and "'row'" in reason


def test_a_run_killed_mid_task_leaves_a_kb_the_next_run_reaches_its_goal_with(
    capfd: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    pytest.importorskip("sim.robot")
    world, kb = world_file(tmp_path), tmp_path / "kb.sqlite"
    env = {**os.environ, "RERUN_ANALYTICS_DIR": str(tmp_path / "rerun")}
    args = ["run", "--world", str(world), "--kb", str(kb), "--frames", PUT_COKE_ON_TABLE]
    child = subprocess.Popen(
        [sys.executable, "-m", "chatbot", *args],
        cwd=tmp_path,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        text=True,
        start_new_session=True,
    )
    try:
        assert child.stdout is not None
        picked = False
        for line in child.stdout:
            event = json.loads(line)
            step = event.get("step") or {}
            if event.get("event") == "step_done" and step.get("action") == "pickup":
                picked = True  # the KB now has the coke in the robot's hand
                break
        child.send_signal(signal.SIGKILL)
        child.wait(timeout=30)
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(child.pid, signal.SIGKILL)  # its simulator child, if still there
    assert picked and child.returncode == -signal.SIGKILL
    assert run(capfd, world, kb, BRING_COKE) == (0, "reached")
