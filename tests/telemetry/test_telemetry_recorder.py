"""The rerun recording of a sim run reads back with the house, the path and detections."""

from __future__ import annotations

import threading
from pathlib import Path

import pyarrow as pa
import pytest
import rerun.chunk as rrc
from telemetry_rrd import Chunks, column, read_rrd

from chatbot.telemetry import RecorderError, executive_listener, open_recorder, paths
from kb.robot import Step
from kb.world import parse_world
from sim.engine import Sim
from sim.skills import SKILLS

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
    """Record the three steps twice, in a fresh house each time (as after /reset)."""
    recorder = open_recorder(f"save:{path}")
    assert recorder is not None
    for house in (1, 2):
        sim = Sim(parse_world(HOUSE), skills=SKILLS, frame_sink=recorder.log_frame)
        try:
            recorder.log_house(sim.scene())
            recorder.log_person(f"find the cup, take {house}")
            for step in STEPS:
                recorder.log_outcome(sim.execute(step, 60))
            recorder.log_robot(f"I found the cup, take {house}.")
        finally:
            sim.close()
    recorder.close()


@pytest.fixture(scope="module")
def chunks(tmp_path_factory: pytest.TempPathFactory) -> Chunks:
    path = tmp_path_factory.mktemp("rrd") / "run.rrd"
    # The module-scoped recording is made outside the per-test analytics fixture.
    with pytest.MonkeyPatch.context() as patch:
        for variable in ("XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME"):
            folder = path.parent / variable.lower()
            folder.mkdir()
            patch.setenv(variable, str(folder))
        record_run(path)
    return read_rrd(path)


def is_static(batch: pa.RecordBatch) -> bool:
    return not any(t in batch.schema.names for t in TIMELINES)


TIMELINES = (paths.TIMELINE_SIM, paths.TIMELINE_STEP, paths.TIMELINE_TASK)


def test_the_recording_holds_the_house_with_labelled_furniture(chunks: Chunks) -> None:
    for entity in (paths.FLOORS, paths.WALLS, paths.FURNITURE):
        assert "/" + entity in chunks
    labels = column(chunks["/" + paths.FURNITURE], "Boxes3D:labels")
    assert ["desk", "kitchen_table"] in labels


def test_the_static_scenery_is_logged_once_as_static(chunks: Chunks) -> None:
    for entity in (paths.FLOORS, paths.WALLS, paths.FURNITURE):
        batches = chunks["/" + entity]
        assert all(is_static(b) for b in batches)
        assert sum(b.num_rows for b in batches) == 1  # two houses built, one logged


def test_the_world_is_z_up(chunks: Chunks) -> None:
    assert column(chunks["/"], "ViewCoordinates:xyz") == [[[3, 5, 1]]]  # right-handed, z up


def test_the_robot_model_comes_from_its_urdf_as_static(chunks: Chunks) -> None:
    model = [e for e in chunks if e.startswith("/robot/semplan_robot/visual_geometries/")]
    assert any("/base_link/" in e for e in model) and any("/upper_arm/" in e for e in model)
    assert all(is_static(b) for e in model for b in chunks[e])


def test_the_robot_base_moves_by_transform_on_the_sim_timeline(chunks: Chunks) -> None:
    batches = chunks["/" + paths.ROBOT]
    assert len(column(batches, "Transform3D:translation")) > 20
    assert "Boxes3D:half_sizes" not in {n for b in batches for n in b.schema.names}


def test_the_arm_joints_move_by_transforms_between_urdf_frames(chunks: Chunks) -> None:
    shoulder = chunks[f"/{paths.ROBOT_JOINTS}/shoulder"]
    assert column(shoulder, "Transform3D:child_frame")[0] == ["upper_arm"]
    assert len(column(shoulder, "Transform3D:quaternion")) > 2  # the arm moved to find


def test_the_camera_is_a_pinhole_under_the_robot(chunks: Chunks) -> None:
    camera = chunks["/" + paths.CAMERA]
    assert column(camera, "Pinhole:resolution") == [[[160.0, 120.0]]]
    assert all(is_static(b) for b in camera if "Pinhole:resolution" in b.schema.names)
    assert column(camera, "Transform3D:translation")  # placed in the robot's frame


def test_the_camera_images_are_jpeg_and_the_segmentation_is_there(chunks: Chunks) -> None:
    media = column(chunks["/" + paths.CAMERA_RGB], "EncodedImage:media_type")
    assert media and all(row == ["image/jpeg"] for row in media)
    assert column(chunks["/" + paths.CAMERA_SEGMENTATION], "SegmentationImage:buffer")


def test_an_object_is_drawn_once_and_moved_by_transforms(chunks: Chunks) -> None:
    cup = chunks[f"/{paths.OBJECTS}/cup1"]
    assert len(column(cup, "Boxes3D:half_sizes")) == 1  # in both houses, the same box
    assert column(cup, "Transform3D:translation")


def test_the_robot_path_runs_from_the_study_into_the_kitchen(chunks: Chunks) -> None:
    strips = column(chunks[f"/{paths.ROBOT_PATH}/0"], "LineStrips3D:strips")
    last = strips[-1][0]
    assert last[0][0] < 4.0 < last[-1][0]
    assert len(last) > 10


def test_the_detections_carry_their_labels_and_places(chunks: Chunks) -> None:
    labels = column(chunks["/" + paths.DETECTIONS], "Points3D:labels")
    assert any("medium white cup @ kitchen_table" in row for row in labels)


def test_outcomes_are_logged_as_events(chunks: Chunks) -> None:
    texts = column(chunks["/" + paths.EVENT_LOG], "TextLog:text")
    assert any("[succeeded] findObj(cup1, kitchen_table)" in t for (t,) in texts)


def test_the_dialogue_is_in_the_recording_on_the_sim_timeline(chunks: Chunks) -> None:
    person = chunks["/" + paths.PERSON_LINES]
    robot = chunks["/" + paths.ROBOT_LINES]
    assert column(person, "TextLog:text") == [["find the cup, take 1"], ["find the cup, take 2"]]
    assert column(robot, "TextLog:text") == [
        ["I found the cup, take 1."],
        ["I found the cup, take 2."],
    ]
    said, answered = column(person, paths.TIMELINE_SIM), column(robot, paths.TIMELINE_SIM)
    # the second line comes before the new house's first frame: at the old last time
    assert said[0] < answered[0] <= said[1] < answered[1]


def test_every_timeline_only_goes_forward_across_a_new_house(chunks: Chunks) -> None:
    rows = sorted(
        (row_id, {t: b.column(t)[i].as_py() for t in TIMELINES if t in b.schema.names})
        for batches in chunks.values()
        for b in batches
        for i, row_id in enumerate(b.column("rerun.controls.RowId").to_pylist())
        if not is_static(b)
    )
    for timeline in TIMELINES:
        values = [times[timeline] for _, times in rows if timeline in times]
        assert values == sorted(values), timeline


def test_a_new_house_seen_from_another_thread_clears_the_old_path_at_its_own_time(
    tmp_path: Path,
) -> None:
    # as in the chat: each house's frames come from its own robot's thread
    path = tmp_path / "threads.rrd"
    recorder = open_recorder(f"save:{path}")
    assert recorder is not None
    for _ in (1, 2):
        sim = Sim(parse_world(HOUSE), skills=SKILLS, frame_sink=recorder.log_frame)
        try:
            recorder.log_house(sim.scene())
            worker = threading.Thread(target=sim.execute, args=(STEPS[0], 60))
            worker.start()
            worker.join()
        finally:
            sim.close()
    recorder.close()
    chunks = read_rrd(path)
    first_path = column(chunks[f"/{paths.ROBOT_PATH}/0"], paths.TIMELINE_SIM)
    (cleared,) = column(chunks[f"/{paths.ROBOT_PATH}"], paths.TIMELINE_SIM)
    assert cleared > max(first_path)


def test_the_second_house_counts_its_steps_on_from_the_first(chunks: Chunks) -> None:
    steps = column(chunks["/" + paths.EVENT_LOG], paths.TIMELINE_STEP)
    assert steps == [1, 2, 3, 4, 5, 6]  # an outcome per step, not 1, 2, 3 twice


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
    assert texts == [["[planned] (1 step)"], ["[step_started] moveTo(desk, study)"]]


def test_the_event_log_says_what_an_observation_found(tmp_path: Path) -> None:
    path = tmp_path / "events.rrd"
    listener = executive_listener(f"save:{path}")
    step = {"index": 0, "action": "look", "args": ["table"], "text": "look on the table"}
    seen = {"seen": ["cup_1"], "new": ["cup_1"], "gone": ["coke_1"], "searched": ["table"]}
    listener(FakeEvent({"event": "observed", "step": step, **seen}))
    listener.close()
    texts = [
        t
        for chunk in rrc.RrdReader(path).stream().to_chunks()
        if chunk.entity_path == "/plan/events"
        for t in chunk.to_record_batch().column("TextLog:text").to_pylist()
    ]
    assert texts == [["[observed] look on the table new: cup_1; gone: coke_1; searched: table"]]
