"""The child-process host gives a dead, stopped or hung simulator up within seconds."""

from __future__ import annotations

import os
import signal
import time

import pytest
from sim_worlds import world

from kb.robot import SkillStatus, Step
from sim.layout import SimError
from sim.process import Watchdog
from sim.robot import Host, SimRobot
from sim.script import Do, ScriptError, load_script

TO_KITCHEN = Step("moveIn", ("kitchen", "study", "door_sk"))
BACK = Step("moveIn", ("study", "kitchen", "door_sk"))
QUICK = Watchdog(silence_s=1.0, stall_s=1.0)


def _robot(events: list[dict[str, object]]) -> SimRobot:
    w = world()
    return SimRobot(w, load_script(events, w), watchdog=QUICK)


def test_a_killed_simulator_is_lost_at_once_and_stays_lost() -> None:
    with _robot([{"when": {"step": 1}, "do": "kill_sim"}]) as robot:
        outcome = robot.execute(TO_KITCHEN, timeout_s=60)
        again = robot.execute(BACK, timeout_s=60)
    assert outcome.status is SkillStatus.LOST
    assert outcome.reason == "the simulator stopped (its process ended)"
    assert again.status is SkillStatus.LOST


def test_a_simulator_stopped_whole_is_given_up_after_its_silence_limit() -> None:
    with _robot([{"when": {"step": 2}, "do": "freeze_sim"}]) as robot:
        assert robot.execute(TO_KITCHEN, timeout_s=60).ok
        began = time.monotonic()
        outcome = robot.execute(BACK, timeout_s=60)
        waited = time.monotonic() - began
    assert outcome.status is SkillStatus.LOST
    assert "no sign of life" in outcome.reason
    assert waited < 10  # the step's own limit is 60 s


def test_a_hung_physics_loop_is_given_up_when_its_clock_stands_still() -> None:
    with _robot([{"when": {"step": 1}, "do": "hang_sim"}]) as robot:
        outcome = robot.execute(TO_KITCHEN, timeout_s=60)
    assert outcome.status is SkillStatus.LOST
    assert "clock stood still" in outcome.reason


def test_a_child_stopped_from_outside_is_given_up_too() -> None:
    with SimRobot(world(), watchdog=QUICK) as robot:
        os.kill(robot._impl._process.pid, signal.SIGSTOP)  # type: ignore[union-attr]
        outcome = robot.execute(TO_KITCHEN, timeout_s=60)
    assert outcome.status is SkillStatus.LOST


def test_the_truth_of_a_lost_simulator_is_refused_with_the_reason() -> None:
    with _robot([{"when": {"step": 1}, "do": "kill_sim"}]) as robot:
        robot.execute(TO_KITCHEN, timeout_s=60)
        with pytest.raises(RuntimeError, match="simulator stopped"):
            robot.truth()


def test_a_healthy_step_is_not_cut_off_by_the_watchdog() -> None:
    with SimRobot(world(), watchdog=QUICK) as robot:
        assert robot.execute(TO_KITCHEN, timeout_s=60).ok


def test_a_simulator_fault_needs_a_step_trigger() -> None:
    with pytest.raises(ScriptError, match="step"):
        load_script([{"do": "kill_sim"}], world())
    with pytest.raises(ScriptError, match="step"):
        load_script([{"when": {"arrive": "desk"}, "do": "hang_sim"}], world())


def test_a_simulator_fault_is_read_with_its_step() -> None:
    script = load_script([{"when": {"step": 3}, "do": "freeze_sim"}], world())
    assert script.sim_fault_at(3) is Do.FREEZE_SIM
    assert script.sim_fault_at(2) is None


def test_the_thread_host_refuses_simulator_faults() -> None:
    w = world()
    with pytest.raises(SimError, match="own process"):
        SimRobot(w, load_script([{"when": {"step": 1}, "do": "kill_sim"}], w), host=Host.THREAD)
