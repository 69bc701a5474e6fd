"""What the session records before the recording is open reaches it, in order."""

from __future__ import annotations

from typing import Any

from chatbot.session import Busy, RobotSaid, SessionEvent, TaskEnded
from chatbot.telemetry.late import LateRecording


class FakeRecorder:
    """Takes the calls a Recorder would, as (what, item) in arrival order."""

    def __init__(self) -> None:
        self.calls: list[tuple[str, Any]] = []

    def log_person(self, text: str) -> None:
        self.calls.append(("person", text))

    def log_robot(self, text: str, *, warning: bool = False) -> None:
        self.calls.append(("robot", (text, warning)))

    def log_house(self, scene: Any) -> None:
        self.calls.append(("house", scene))

    def log_frame(self, frame: Any) -> None:
        self.calls.append(("frame", frame))


def test_early_lines_house_and_frames_are_replayed_in_order_then_passed_straight_on() -> None:
    recording = LateRecording()
    shown: list[SessionEvent] = []
    emit = recording.wrap(shown.append)
    recording.house("house A")
    recording.person("bring me a coke")
    emit(RobotSaid("OK, I will bring you a coke."))
    recording.frame("frame 1")
    recorder = FakeRecorder()
    recording.attach(recorder)  # type: ignore[arg-type]
    emit(TaskEnded(False, "I could not find a coke."))
    assert recorder.calls == [
        ("house", "house A"),
        ("person", "bring me a coke"),
        ("robot", ("OK, I will bring you a coke.", False)),
        ("frame", "frame 1"),
        ("robot", ("I could not find a coke.", True)),
    ]
    assert len(shown) == 2  # the chat is shown every line as it comes, recorded or not


def test_only_robot_lines_and_errors_are_recorded_not_busy_news() -> None:
    recording = LateRecording()
    emit = recording.wrap(lambda event: None)
    emit(Busy(True, "loading the language models"))
    recorder = FakeRecorder()
    recording.attach(recorder)  # type: ignore[arg-type]
    assert recorder.calls == []


def test_frames_past_the_limit_are_dropped_before_it_opens_never_the_lines() -> None:
    recording = LateRecording(frames_kept=2)
    for n in range(5):
        recording.frame(f"frame {n}")
    recording.person("stop")
    recorder = FakeRecorder()
    recording.attach(recorder)  # type: ignore[arg-type]
    assert recorder.calls == [("frame", "frame 0"), ("frame", "frame 1"), ("person", "stop")]
    assert recording.frames_dropped == 3


def test_a_closed_recording_keeps_nothing() -> None:
    recording = LateRecording()
    recording.person("hello")
    recording.close()
    recording.person("still there?")
    recorder = FakeRecorder()
    recording.attach(recorder)  # type: ignore[arg-type]
    assert recorder.calls == []
