"""Every transcript in transcripts/ passes on the real stack.

The shipped stanza models, the dialogue manager, clingo, the executive and the pybullet
simulator (in its child process) run headless, exactly as `semplan replay` runs them.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from robot_words import internal_names

from chatbot.nlu.pipeline import load_parser
from chatbot.nlu.understand import Parser
from chatbot.replay import replay

TRANSCRIPTS = sorted((Path(__file__).resolve().parents[2] / "transcripts").glob("*.yaml"))


@pytest.fixture(scope="module")
def parser() -> Parser:
    return load_parser()


def test_there_are_the_five_scenarios_and_ten_more() -> None:
    names = [p.name for p in TRANSCRIPTS]
    assert sum(name.startswith("scenario") for name in names) == 5
    assert len(names) >= 15


@pytest.mark.parametrize("path", TRANSCRIPTS, ids=lambda p: p.stem)
def test_the_transcript_passes(path: Path, parser: Parser) -> None:
    result = replay(path, parser)
    assert result.passed, "\n".join([*result.failures, "robot said:", *result.said])
    assert not internal_names(result.said), internal_names(result.said)
