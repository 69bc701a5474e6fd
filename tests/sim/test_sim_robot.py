"""SimRobot: the Robot protocol over a Sim in a child process (default) or a thread."""

from __future__ import annotations

import dataclasses
import threading
import time

import pytest
from sim_worlds import BOWL, world

from kb.robot import Robot, SkillOutcome, SkillStatus, Step
from kb.worldspec import ObjectSpec
from sim.layout import SimError
from sim.robot import Host, SimRobot
from sim.scene import SceneFrame

TO_KITCHEN = Step("moveIn", ("kitchen", "study", "door_sk"))


@pytest.mark.parametrize("host", [Host.THREAD, Host.PROCESS])
def test_a_step_runs_and_its_observations_can_be_drained(host: Host) -> None:
    with SimRobot(world(), host=host) as robot:
        outcome = robot.execute(TO_KITCHEN, timeout_s=60)
        assert outcome.status is SkillStatus.SUCCEEDED
        observed = robot.observe()
    assert observed and observed[-1].robot_room == "kitchen"


def test_the_sim_robot_satisfies_the_robot_protocol() -> None:
    with SimRobot(world(), host=Host.THREAD) as robot:
        driver: Robot = robot
        assert driver.execute(Step("findObj", ("x", "desk")), 5).status is SkillStatus.REFUSED


def test_a_house_the_sim_cannot_build_is_refused_when_the_robot_is_made() -> None:
    base = world()
    bowls = tuple(ObjectSpec(f"b{i}", "bowl", "desk", None, "big", None, None) for i in range(30))
    crowded = dataclasses.replace(base, truth=dataclasses.replace(base.truth, objects=bowls))
    with pytest.raises(SimError, match="does not fit on desk"):
        SimRobot(crowded)


def test_stop_from_another_thread_ends_the_running_step() -> None:
    outcomes: list[SkillOutcome] = []
    with SimRobot(world()) as robot:
        worker = threading.Thread(target=lambda: outcomes.append(robot.execute(TO_KITCHEN, 60)))
        worker.start()
        deadline = time.monotonic() + 30
        while not robot.observe() and time.monotonic() < deadline:
            time.sleep(0.005)  # the first glance on the way: the robot is driving
        robot.stop()
        worker.join(timeout=30)
    assert [o.status for o in outcomes] == [SkillStatus.STOPPED]


def test_frames_cross_from_the_child_process_to_the_sink() -> None:
    frames: list[SceneFrame] = []
    with SimRobot(world(BOWL), frame_sink=frames.append) as robot:
        robot.execute(Step("findObj", ("bowl1", "desk")), 60)
    assert any(f.shot is not None for f in frames)
    assert {t.id for t in frames[-1].things} >= {"bowl1", "jamie"}


def test_a_closed_robot_refuses_steps() -> None:
    robot = SimRobot(world(), host=Host.THREAD)
    robot.close()
    assert robot.execute(TO_KITCHEN, timeout_s=60).status is SkillStatus.REFUSED


def test_a_failing_frame_sink_is_dropped_and_the_robot_goes_on(
    capsys: pytest.CaptureFixture[str],
) -> None:
    def broken(frame: SceneFrame) -> None:
        raise OSError("viewer went away")

    with SimRobot(world(), frame_sink=broken, host=Host.THREAD) as robot:
        outcome = robot.execute(TO_KITCHEN, timeout_s=60)
    assert outcome.status is SkillStatus.SUCCEEDED
    assert "frame sink failed" in capsys.readouterr().err


def test_a_skill_that_crashes_fails_the_step_instead_of_raising(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    import sim.skills

    def crash(sim: object, step: Step) -> tuple[SkillStatus, str]:
        raise KeyError("bug")

    monkeypatch.setattr(sim.skills, "SKILLS", {"moveIn": crash})
    with SimRobot(world(), host=Host.THREAD) as robot:
        outcome = robot.execute(TO_KITCHEN, timeout_s=60)
    assert outcome.status is SkillStatus.FAILED
    assert "the simulator failed" in outcome.reason
    capsys.readouterr()
