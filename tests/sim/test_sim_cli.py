"""`semplan sim`: a tour or given skills, printed as text or JSON, with a recording."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from sim_worlds import CUP, HOUSE

from chatbot.cli import main

SKILLS = (
    "moveIn(kitchen, study, door_sk); moveTo(kitchen_table, kitchen); findObj(cup1, kitchen_table)"
)


@pytest.fixture
def world_file(tmp_path: Path) -> Path:
    path = tmp_path / "two_rooms.yaml"
    path.write_text(
        HOUSE.replace("DOOR_OPEN", "true").replace("PEOPLE\n", "").replace("OBJECTS", CUP)
    )
    return path


@pytest.fixture(autouse=True)
def rerun_home(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    for variable in ("XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME"):
        (tmp_path / variable).mkdir()
        monkeypatch.setenv(variable, str(tmp_path / variable))


def test_skills_run_and_print_only_json(
    world_file: Path, capfd: pytest.CaptureFixture[str]
) -> None:
    status = main(["sim", "--world", str(world_file), "--skills", SKILLS, "--json"])
    report = json.loads(capfd.readouterr().out)
    assert status == 0
    assert [s["status"] for s in report["steps"]] == ["succeeded"] * 3
    assert report["steps"][-1]["searched"] == ["kitchen_table"]
    assert [d["label"] for d in report["steps"][-1]["detections"]] == ["cup"]


def test_the_tour_visits_every_room_and_saves_a_recording(
    world_file: Path, tmp_path: Path, capfd: pytest.CaptureFixture[str]
) -> None:
    rrd = tmp_path / "tour.rrd"
    status = main(["sim", "--world", str(world_file), "--save", str(rrd)])
    out = capfd.readouterr().out
    assert status == 0
    assert "moveIn(kitchen, study, door_sk): succeeded" in out
    assert rrd.stat().st_size > 0


def test_skills_that_do_not_parse_exit_2_with_a_message(
    world_file: Path, capfd: pytest.CaptureFixture[str]
) -> None:
    status = main(["sim", "--world", str(world_file), "--skills", "moveTo(desk study"])
    assert status == 2
    assert "not written as action(arg, ...)" in capfd.readouterr().err


def test_a_failed_step_makes_the_exit_status_1(
    world_file: Path, capfd: pytest.CaptureFixture[str]
) -> None:
    status = main(["sim", "--world", str(world_file), "--skills", "findObj(cup1, desk)", "--json"])
    report = json.loads(capfd.readouterr().out)
    assert status == 1
    assert report["steps"][0]["status"] == "failed"


def test_events_naming_nothing_real_exit_2(
    world_file: Path, tmp_path: Path, capfd: pytest.CaptureFixture[str]
) -> None:
    events = tmp_path / "events.yaml"
    events.write_text("- {do: remove, object: coke9}\n")
    status = main(["sim", "--world", str(world_file), "--events", str(events), "--json"])
    assert status == 2
    assert "no object 'coke9'" in json.loads(capfd.readouterr().out)["error"]


def test_a_world_the_sim_cannot_build_exits_2(
    tmp_path: Path, capfd: pytest.CaptureFixture[str]
) -> None:
    crowded = "\n".join(
        f"    - {{id: bowl{i}, type: bowl, on: desk, size: big}}" for i in range(30)
    )
    path = tmp_path / "crowded.yaml"
    path.write_text(
        HOUSE.replace("DOOR_OPEN", "true").replace("PEOPLE\n", "").replace("OBJECTS", crowded)
    )
    status = main(["sim", "--world", str(path)])
    assert status == 2
    assert "cannot build this world" in capfd.readouterr().err
