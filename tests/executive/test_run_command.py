"""`semplan run`: JSON lines on stdout, exit codes, clear messages for bad input."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from exec_worlds import HOUSE

from chatbot.cli import main

COKE_ON_TABLE = "    - {id: coke1, type: coke, on: kitchen_table, colour: red, size: small}"
BRING_COKE = json.dumps(
    [{"action": "bring", "object": "coke", "source": "kitchen", "goal": "speaker"}]
)


def world_file(tmp_path: Path) -> Path:
    path = tmp_path / "row.yaml"
    path.write_text(
        HOUSE.replace("TRUTH", COKE_ON_TABLE).replace("KNOWN", "    []").replace("DOORS", ""),
        encoding="utf-8",
    )
    return path


def lines(text: str) -> list[dict[str, object]]:
    return [json.loads(line) for line in text.splitlines() if line.strip()]


def test_bad_frames_json_exits_2_with_a_json_message(capfd: pytest.CaptureFixture[str]) -> None:
    status = main(["run", "--frames", "[{"])
    (line,) = lines(capfd.readouterr().out)
    assert status == 2 and line["outcome"] == "error" and "not valid JSON" in str(line["reason"])


def test_a_missing_world_file_exits_2_naming_it(
    capfd: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    status = main(["run", "--world", str(tmp_path / "none.yaml"), "--frames", BRING_COKE])
    (line,) = lines(capfd.readouterr().out)
    assert status == 2 and "none.yaml" in str(line["reason"])


def test_an_events_file_naming_nothing_real_exits_2(
    capfd: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    events = tmp_path / "events.yaml"
    events.write_text("- {do: remove, object: unicorn}\n", encoding="utf-8")
    status = main(
        [
            "run",
            "--world",
            str(world_file(tmp_path)),
            "--frames",
            BRING_COKE,
            "--events",
            str(events),
        ]
    )
    (line,) = lines(capfd.readouterr().out)
    assert status == 2 and "unicorn" in str(line["reason"])


def test_an_unknown_rerun_mode_exits_2(capfd: pytest.CaptureFixture[str]) -> None:
    status = main(["run", "--frames", BRING_COKE, "--rerun", "upload"])
    (line,) = lines(capfd.readouterr().out)
    assert status == 2 and "--rerun" in str(line["reason"])


def test_a_run_prints_events_then_the_outcome_as_json_lines(
    capfd: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    pytest.importorskip("sim.robot")
    status = main(["run", "--world", str(world_file(tmp_path)), "--frames", BRING_COKE])
    out = lines(capfd.readouterr().out)
    assert status == 0
    assert out[0]["event"] in ("assumed", "planned") and out[-1]["outcome"] == "reached"
    assert all("event" in line for line in out[:-1])


def test_a_run_with_a_kb_file_keeps_what_it_saw(
    capfd: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    pytest.importorskip("sim.robot")
    from kb.store import KnowledgeBase

    store = tmp_path / "kb.sqlite"
    main(["run", "--world", str(world_file(tmp_path)), "--kb", str(store), "--frames", BRING_COKE])
    capfd.readouterr()
    with KnowledgeBase(store) as kb:
        assert any(
            f.fact.pred.value == "isHeld" and f.fact.args[1] == "jamie" for f in kb.beliefs()
        )


def test_a_recording_in_a_missing_folder_exits_2(
    capfd: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    pytest.importorskip("rerun")
    status = main(["run", "--frames", BRING_COKE, "--rerun", f"save:{tmp_path}/no/such/run.rrd"])
    (line,) = lines(capfd.readouterr().out)
    assert status == 2 and "no such folder" in str(line["reason"])


def test_a_run_with_rerun_save_writes_the_recording(
    capfd: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    pytest.importorskip("rerun")
    pytest.importorskip("sim.robot")
    recording = tmp_path / "run.rrd"
    status = main(
        [
            "run",
            "--world",
            str(world_file(tmp_path)),
            "--frames",
            BRING_COKE,
            "--rerun",
            f"save:{recording}",
        ]
    )
    capfd.readouterr()
    assert status == 0 and recording.stat().st_size > 0
