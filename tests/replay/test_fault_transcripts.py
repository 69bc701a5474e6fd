"""Every fault-injected transcript in transcripts/faults/ passes on the real stack.

Grasps that slip, things moved or taken away, blocked doors, people who move or
leave, things that exist nowhere, a simulator killed, stopped or hung: each ends in
success or in a true, plain report, with the robot back at the person where it can
move at all (issue 16).
"""

from __future__ import annotations

from pathlib import Path

import pytest
from robot_words import internal_names

from chatbot.nlu.pipeline import load_parser
from chatbot.nlu.understand import Parser
from chatbot.replay import replay
from chatbot.transcript import Outcome, load_transcript

FAULTS = sorted((Path(__file__).resolve().parents[2] / "transcripts" / "faults").glob("*.yaml"))


@pytest.fixture(scope="module")
def parser() -> Parser:
    return load_parser()


def test_there_are_at_least_thirty_fault_transcripts() -> None:
    assert len(FAULTS) >= 30


@pytest.mark.parametrize("path", FAULTS, ids=lambda p: p.stem)
def test_a_failure_ending_is_checked_against_what_happened(path: Path) -> None:
    expect = load_transcript(path).expect
    if expect.outcome is Outcome.FAILED:
        assert expect.report, "a failed ending must say which words it expects"


@pytest.mark.parametrize("path", FAULTS, ids=lambda p: p.stem)
def test_the_fault_transcript_passes(path: Path, parser: Parser) -> None:
    result = replay(path, parser)
    assert result.passed, "\n".join([*result.failures, "robot said:", *result.said])
    assert not internal_names(result.said), internal_names(result.said)
