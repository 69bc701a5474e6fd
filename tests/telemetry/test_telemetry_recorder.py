"""The rerun recording of a sim run reads back with the house, the path and detections."""

from __future__ import annotations

from pathlib import Path

import pyarrow as pa
import pytest
import rerun.chunk as rrc

from chatbot.telemetry import RecorderError, executive_listener, open_recorder, paths
from kb.robot import Step
from kb.world import parse_world
from sim.engine import Sim

HOUSE = """\
name: telemetry_house
speaker: jamie
seed: 1
house:
  rooms:
    - {id: study, x: [0, 4], y: [0, 4]}
    - {id: kitchen, x: [4, 8], y: [0, 4]}
  doors:
    - {id: door_sk, rooms: [study, kitchen], at: [4, 2], open: true}
  furniture:
    - {id: desk, type: desk, room: study, at: [1.0, 0.5], size: [1.2, 0.6, 0.75]}
    - {id: kitchen_table, type: table, room: kitchen, at: [6, 2.6], size: [1.2, 0.8, 0.75]}
truth:
  robot: {room: study, near: desk}
  people:
    - {id: jamie, name: Jamie, gender: male, room: study, near: desk}
  objects:
    - {id: cup1, type: cup, on: kitchen_table, colour: white, size: medium}
knowledge:
  robot: {room: study, near: desk}
  people:
    - {id: jamie, name: Jamie, gender: male}
"""
STEPS = (
    Step("moveIn", ("kitchen", "study", "door_sk")),
    Step("moveTo", ("kitchen_table", "kitchen")),
    Step("findObj", ("cup1", "kitchen_table")),
)


def record_run(path: Path) -> None:
    recorder = open_recorder(f"save:{path}")
    assert recorder is not None
    sim = Sim(parse_world(HOUSE), frame_sink=recorder.log_frame)
    try:
        recorder.log_house(sim.scene())
        for number, step in enumerate(STEPS, start=1):
            recorder.log_outcome(sim.execute(step, 60), sim.time, number)
    finally:
        sim.close()
        recorder.close()


@pytest.fixture(scope="module")
def chunks(tmp_path_factory: pytest.TempPathFactory) -> dict[str, list[pa.RecordBatch]]:
    path = tmp_path_factory.mktemp("rrd") / "run.rrd"
    # The module-scoped recording is made outside the per-test analytics fixture.
    with pytest.MonkeyPatch.context() as patch:
        for variable in ("XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME"):
            folder = path.parent / variable.lower()
            folder.mkdir()
            patch.setenv(variable, str(folder))
        record_run(path)
    by_path: dict[str, list[pa.RecordBatch]] = {}
    for chunk in rrc.RrdReader(path).stream().to_chunks():
        by_path.setdefault(chunk.entity_path, []).append(chunk.to_record_batch())
    return by_path


def column(batches: list[pa.RecordBatch], name: str) -> list[object]:
    return [v for b in batches if name in b.schema.names for v in b.column(name).to_pylist()]


def test_the_recording_holds_the_house_with_labelled_furniture(chunks: dict) -> None:
    for entity in (paths.FLOORS, paths.WALLS, paths.FURNITURE):
        assert "/" + entity in chunks
    labels = column(chunks["/" + paths.FURNITURE], "Boxes3D:labels")
    assert ["desk", "kitchen_table"] in labels


def test_the_robot_path_runs_from_the_study_into_the_kitchen(chunks: dict) -> None:
    strips = column(chunks["/" + paths.ROBOT_PATH], "LineStrips3D:strips")
    last = strips[-1][0]
    assert last[0][0] < 4.0 < last[-1][0]
    assert len(last) > 20


def test_the_robot_base_is_logged_on_the_sim_timeline(chunks: dict) -> None:
    times = column(chunks["/" + paths.ROBOT_BASE], paths.TIMELINE_SIM)
    assert len(times) > 20
    assert times == sorted(times)


def test_the_detections_carry_their_labels_and_places(chunks: dict) -> None:
    labels = column(chunks["/" + paths.DETECTIONS], "Points3D:labels")
    assert any("medium white cup @ kitchen_table" in row for row in labels)


def test_the_camera_images_and_segmentation_are_there(chunks: dict) -> None:
    assert "/" + paths.CAMERA_RGB in chunks
    assert "/" + paths.CAMERA_SEGMENTATION in chunks


def test_outcomes_are_logged_as_text(chunks: dict) -> None:
    texts = column(chunks["/" + paths.OUTCOME_LOG], "TextLog:text")
    assert any("findObj(cup1, kitchen_table): succeeded" in t for (t,) in texts)


def test_an_unknown_recording_mode_is_refused() -> None:
    with pytest.raises(RecorderError, match="save:PATH, spawn or off"):
        open_recorder("tape")


def test_a_recording_in_a_missing_folder_is_refused(tmp_path: Path) -> None:
    with pytest.raises(RecorderError, match="no such folder"):
        open_recorder(f"save:{tmp_path}/nowhere/run.rrd")


class FakeEvent:
    def __init__(self, data: dict[str, object]) -> None:
        self.data = data

    def to_json(self) -> dict[str, object]:
        return self.data


def test_executive_events_are_logged_as_text(tmp_path: Path) -> None:
    path = tmp_path / "events.rrd"
    listener = executive_listener(f"save:{path}")
    step = {"index": 0, "action": "moveTo", "args": ["desk", "study"], "text": ""}
    listener(FakeEvent({"event": "planned", "plan": [step]}))
    listener(FakeEvent({"event": "step_started", "step": step}))
    listener.close()
    texts = [
        t
        for chunk in rrc.RrdReader(path).stream().to_chunks()
        if chunk.entity_path == "/plan/events"
        for t in chunk.to_record_batch().column("TextLog:text").to_pylist()
    ]
    assert texts == [["[planned]"], ["[step_started] moveTo(desk, study)"]]
