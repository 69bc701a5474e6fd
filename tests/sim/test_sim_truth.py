"""The ground-truth query that transcript checks use (never the robot)."""

from __future__ import annotations

from kb.robot import ObjectRef, SkillStatus, Step
from kb.world import load_world
from sim.robot import SimRobot


def test_truth_shows_where_objects_rest_and_who_holds_them() -> None:
    world = load_world()
    with SimRobot(world, host="thread") as robot:
        truth = robot.truth()
    assert {t.id for t in truth.placed_on("cupboard")} == {"coke1", "coke2", "beer1"}
    assert truth.robot_room == "study"


def test_truth_from_the_child_process_matches_a_pickup() -> None:
    world = load_world()
    with SimRobot(world) as robot:
        steps = [
            Step("moveIn", ("kitchen", "study", "door_study_kitchen")),
            Step("moveTo", ("kitchen_table", "kitchen")),
            Step("pickup", ("cup1", "kitchen_table", "hand"), (ObjectRef("cup1", "cup"),)),
        ]
        for step in steps:
            assert robot.execute(step, 120).status is SkillStatus.SUCCEEDED
        truth = robot.truth()
    assert [t.type for t in truth.held_by("robot")] == ["cup"]
    assert truth.robot_near == "kitchen_table"
