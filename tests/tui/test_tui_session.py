"""The session boundary: event invariants, the worker, and the --rerun option."""

from __future__ import annotations

import threading
from datetime import datetime
from pathlib import Path

import pytest

from chatbot.session import (
    BackendError,
    Busy,
    PlanShown,
    RerunMode,
    RerunTarget,
    RobotSaid,
    RobotStatus,
    SessionEvent,
    SessionWorker,
    StepState,
    StepStateChanged,
    StepView,
    TaskEnded,
    default_recordings_dir,
    describe_error,
    parse_rerun_option,
    session_recording_target,
)


def test_a_step_view_needs_a_non_negative_index() -> None:
    with pytest.raises(ValueError, match="index"):
        StepView(-1, "go to the kitchen")


def test_a_step_view_needs_text() -> None:
    with pytest.raises(ValueError, match="step text"):
        StepView(0, "  ")


def test_a_plan_must_number_its_steps_from_zero_in_order() -> None:
    with pytest.raises(ValueError, match="0..n-1"):
        PlanShown((StepView(1, "a"), StepView(0, "b")))


def test_an_empty_plan_is_allowed() -> None:
    assert PlanShown(()).steps == ()


def test_a_state_change_needs_a_non_negative_index() -> None:
    with pytest.raises(ValueError, match="index"):
        StepStateChanged(-2, StepState.DONE)


def test_the_robot_cannot_say_nothing() -> None:
    with pytest.raises(ValueError, match="robot text"):
        RobotSaid("")


def test_a_question_cannot_offer_the_same_choice_twice() -> None:
    with pytest.raises(ValueError, match="differ"):
        RobotSaid("Which cup?", ("the cup", "the cup"))


def test_a_question_cannot_offer_a_blank_choice() -> None:
    with pytest.raises(ValueError, match="choice"):
        RobotSaid("Which cup?", ("the cup", " "))


def test_busy_says_what_it_is_busy_with() -> None:
    with pytest.raises(ValueError, match="busy"):
        Busy(True, "")


def test_not_busy_needs_no_reason() -> None:
    assert Busy(False).what == ""


def test_the_robot_status_needs_a_place() -> None:
    with pytest.raises(ValueError, match="place"):
        RobotStatus("")


@pytest.mark.parametrize("make", [lambda: BackendError(""), lambda: TaskEnded(True, "")])
def test_errors_and_outcomes_need_text(make: object) -> None:
    with pytest.raises(ValueError):
        make()  # type: ignore[operator]


def test_the_worker_runs_jobs_in_the_order_posted() -> None:
    done: list[int] = []
    worker = SessionWorker(lambda event: None)
    worker.start()
    for n in range(5):
        worker.post(lambda n=n: done.append(n))
    assert worker.close(2.0)
    assert done == [0, 1, 2, 3, 4]


def test_a_failing_job_becomes_a_backend_error_and_the_next_job_runs() -> None:
    events: list[SessionEvent] = []
    done: list[str] = []
    worker = SessionWorker(events.append)
    worker.start()

    def fail() -> None:
        raise KeyError("coke")

    worker.post(fail)
    worker.post(lambda: done.append("next"))
    assert worker.close(2.0)
    assert events == [BackendError("Something went wrong: 'coke'")]
    assert done == ["next"]


def test_a_closed_worker_takes_no_more_jobs() -> None:
    worker = SessionWorker(lambda event: None)
    worker.start()
    worker.close(2.0)
    with pytest.raises(RuntimeError, match="ended"):
        worker.post(lambda: None)


def test_close_reports_a_worker_still_busy_after_the_timeout() -> None:
    release = threading.Event()
    worker = SessionWorker(lambda event: None)
    worker.start()
    worker.post(lambda: release.wait(5.0))
    assert not worker.close(0.05)
    release.set()
    assert worker.close(2.0)


def test_an_error_without_a_message_is_described_by_its_type() -> None:
    assert describe_error(TimeoutError()) == "TimeoutError"


def test_an_error_message_is_one_line() -> None:
    assert describe_error(ValueError("bad\n  world file")) == "bad world file"


@pytest.mark.parametrize(
    ("text", "target"),
    [
        ("spawn", RerunTarget(RerunMode.SPAWN)),
        ("off", RerunTarget(RerunMode.OFF)),
        ("save:run.rrd", RerunTarget(RerunMode.SAVE, Path("run.rrd"))),
        ("save:/tmp/a:b.rrd", RerunTarget(RerunMode.SAVE, Path("/tmp/a:b.rrd"))),
    ],
)
def test_the_rerun_option_reads_its_three_forms(text: str, target: RerunTarget) -> None:
    assert parse_rerun_option(text) == target


@pytest.mark.parametrize("text", ["save", "save:", "spawn:x", "record", ""])
def test_a_bad_rerun_option_is_refused_with_the_forms_it_takes(text: str) -> None:
    with pytest.raises(ValueError, match="spawn, off or save:PATH"):
        parse_rerun_option(text)


def test_a_recording_target_needs_a_file() -> None:
    with pytest.raises(ValueError, match="needs a file"):
        RerunTarget(RerunMode.SAVE)


def test_a_live_viewer_target_has_no_file() -> None:
    with pytest.raises(ValueError):
        RerunTarget(RerunMode.SPAWN, Path("x.rrd"))


def test_recordings_go_under_xdg_state_home_when_it_is_set() -> None:
    environ = {"XDG_STATE_HOME": "/state"}
    assert default_recordings_dir(environ) == Path("/state/semplan/recordings")


def test_recordings_go_under_local_state_without_xdg_state_home() -> None:
    expected = Path.home() / ".local" / "state" / "semplan" / "recordings"
    assert default_recordings_dir({}) == expected


def test_each_session_gets_its_own_recording_named_by_its_start() -> None:
    target = session_recording_target({"XDG_STATE_HOME": "/s"}, datetime(2026, 3, 4, 5, 6, 7))
    assert target == RerunTarget(
        RerunMode.SAVE, Path("/s/semplan/recordings/session-20260304-050607.rrd")
    )
