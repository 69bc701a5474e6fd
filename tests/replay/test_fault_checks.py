"""The end-of-transcript checks for faults: what the robot holds, said once, the report."""

from __future__ import annotations

from pathlib import Path

import pytest

from asp.run.events import Outcome, OutcomeStatus
from chatbot.engine import TaskRecord
from chatbot.replay import check
from chatbot.transcript import Expectations, TranscriptError, load_transcript
from kb.types import TypeHierarchy
from sim.truth import TrueThing, Truth

TYPES = TypeHierarchy()
BOOK_IN_HAND = Truth((TrueThing("book1", "book", "object", None, "robot"),), "study", "jamie")
REPORT = "I could not find Mary: I looked near the sofa. I still have the book."


def failed(reason: str = REPORT) -> list[TaskRecord]:
    return [TaskRecord(frames=(), outcome=Outcome(OutcomeStatus.FAILED, reason))]


def test_what_the_robot_really_holds_is_checked() -> None:
    assert check(Expectations(robot_holding=("book",)), [], BOOK_IN_HAND, [], TYPES) == []
    assert check(Expectations(robot_holding=()), [], BOOK_IN_HAND, [], TYPES)


def test_the_last_report_must_match_every_pattern() -> None:
    expect = Expectations(report=("(?i)could not find Mary", "still have the book"))
    assert check(expect, failed(), BOOK_IN_HAND, [], TYPES) == []
    assert check(expect, failed("done: bring a book"), BOOK_IN_HAND, [], TYPES)


def test_said_once_fails_on_a_repeat() -> None:
    expect = Expectations(said_once=("simulator stopped",))
    once = ["the simulator stopped (its process ended)"]
    assert check(expect, [], BOOK_IN_HAND, once, TYPES) == []
    assert check(expect, [], BOOK_IN_HAND, once * 2, TYPES)


def test_a_line_that_must_not_be_said_fails_when_said() -> None:
    expect = Expectations(not_said=("(?i)closed",))
    assert check(expect, [], BOOK_IN_HAND, ["the simulated robot is closed"], TYPES)


def test_without_a_simulator_a_truth_check_fails_with_the_reason() -> None:
    problems = check(Expectations(robot_near="jamie"), [], "the simulator stopped", [], TYPES)
    assert problems == ["cannot check held, placed or robot: the simulator stopped"]


def test_without_a_simulator_word_checks_still_run() -> None:
    assert check(Expectations(report=("Mary",)), failed(), "gone", [], TYPES) == []


def test_an_unknown_robot_key_is_refused_with_its_line(tmp_path: Path) -> None:
    path = tmp_path / "t.yaml"
    path.write_text("turns: [{user: hi}]\nexpect:\n  robot: {carrying: [book]}\n")
    with pytest.raises(TranscriptError, match="t.yaml:3"):
        load_transcript(path)
