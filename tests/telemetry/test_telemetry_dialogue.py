"""The chat's lines reach the recording: the robot's through its emit, the person's told."""

from __future__ import annotations

from pathlib import Path

from telemetry_rrd import column, read_rrd

from chatbot.session import Busy, RobotSaid, SessionEvent, TaskEnded
from chatbot.telemetry import open_recorder, paths, recording_emit


def test_robot_lines_are_logged_and_every_event_passed_on(tmp_path: Path) -> None:
    path = tmp_path / "chat.rrd"
    recorder = open_recorder(f"save:{path}")
    assert recorder is not None
    shown: list[SessionEvent] = []
    emit = recording_emit(recorder, shown.append)
    recorder.log_person("bring me a coke")
    for event in (Busy(True, "planning"), RobotSaid("OK, I will bring you a coke.")):
        emit(event)
    recorder.close()
    chunks = read_rrd(path)
    assert len(shown) == 2
    assert column(chunks["/" + paths.PERSON_LINES], "TextLog:text") == [["bring me a coke"]]
    said = column(chunks["/" + paths.ROBOT_LINES], "TextLog:text")
    assert said == [["OK, I will bring you a coke."]]


def test_a_failed_task_is_a_warning_on_the_robot_side(tmp_path: Path) -> None:
    path = tmp_path / "failed.rrd"
    recorder = open_recorder(f"save:{path}")
    assert recorder is not None
    recording_emit(recorder, lambda event: None)(TaskEnded(False, "I could not find a coke."))
    recorder.close()
    robot = read_rrd(path)["/" + paths.ROBOT_LINES]
    assert column(robot, "TextLog:text") == [["I could not find a coke."]]
    assert column(robot, "TextLog:level") == [["WARN"]]


def test_a_blank_line_is_not_logged(tmp_path: Path) -> None:
    path = tmp_path / "blank.rrd"
    recorder = open_recorder(f"save:{path}")
    assert recorder is not None
    recorder.log_person("   ")
    recorder.close()
    assert "/" + paths.PERSON_LINES not in read_rrd(path)
