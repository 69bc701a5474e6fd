"""Every recording carries the layout the viewer opens on, naming our entity paths."""

from __future__ import annotations

from pathlib import Path

import pytest
from telemetry_rrd import Chunks, column, read_rrd

from chatbot.telemetry import open_recorder, paths


@pytest.fixture
def blueprint(tmp_path: Path) -> Chunks:
    path = tmp_path / "empty.rrd"
    recorder = open_recorder(f"save:{path}")
    assert recorder is not None
    recorder.close()
    return read_rrd(path, blueprint=True)


def views(blueprint: Chunks) -> dict[str, tuple[str, str, list[str]]]:
    """Return view name -> (kind, origin, contents queries)."""
    found = {}
    for entity, batches in blueprint.items():
        names = column(batches, "ViewBlueprint:display_name")
        if not names:
            continue
        kind = column(batches, "ViewBlueprint:class_identifier")[-1][0]
        origin = column(batches, "ViewBlueprint:space_origin")[-1][0]
        queries = column(blueprint.get(entity + "/ViewContents", []), "ViewContents:query")
        found[names[-1][0]] = (kind, origin, queries[-1] if queries else [])
    return found


def test_the_house_view_shows_the_robot_path_detections_and_knowledge(blueprint: Chunks) -> None:
    kind, origin, contents = views(blueprint)["House"]
    assert (kind, origin) == ("3D", "/")
    for tree in (paths.ROBOT, paths.ROBOT_PATH, paths.KNOWLEDGE, paths.HOUSE):
        assert f"+ /{tree}/**" in contents
    assert f"+ /{paths.DETECTIONS}" in contents


def test_the_house_view_hides_the_documents_and_the_urdf_collision_shapes(
    blueprint: Chunks,
) -> None:
    _, _, contents = views(blueprint)["House"]
    for entity in (paths.KNOWLEDGE_TEXT, paths.KNOWLEDGE_ATOMS):
        assert f"- /{entity}" in contents
    assert f"- /{paths.ROBOT_COLLISIONS}/**" in contents


def test_the_camera_and_its_segmentation_have_views(blueprint: Chunks) -> None:
    found = views(blueprint)
    assert found["Camera"][:2] == ("2D", "/" + paths.CAMERA_RGB)
    assert found["Segmentation"][:2] == ("2D", "/" + paths.CAMERA_SEGMENTATION)


def test_the_plan_current_step_and_knowledge_are_documents(blueprint: Chunks) -> None:
    found = views(blueprint)
    for name, entity in (
        ("Plan", paths.PLAN),
        ("Current step", paths.CURRENT_STEP),
        ("Knowledge", paths.KNOWLEDGE_TEXT),
        ("Plan as atoms", paths.PLAN_ATOMS),
        ("Knowledge as facts", paths.KNOWLEDGE_ATOMS),
    ):
        assert found[name][:2] == ("TextDocument", "/" + entity)


def test_the_counters_are_plotted_and_the_events_logged(blueprint: Chunks) -> None:
    found = views(blueprint)
    assert found["Progress"][:2] == ("TimeSeries", "/" + paths.PROGRESS)
    assert found["Events"][:2] == ("TextLog", "/" + paths.EVENT_LOG)


def test_the_conversation_has_a_view(blueprint: Chunks) -> None:
    assert views(blueprint)["Conversation"][:2] == ("TextLog", "/" + paths.DIALOGUE)


def test_the_time_panel_opens_on_the_sim_timeline(blueprint: Chunks) -> None:
    assert column(blueprint["/time_panel"], "TimePanelBlueprint:timeline") == [[paths.TIMELINE_SIM]]
