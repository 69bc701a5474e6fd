"""A transcript replayed ten times ends the same way ten times (no order-dependent flake).

The one replayed searches and replans (a look-alike thing, a belief shown false, a new
plan), where an unordered set or a race would show first: each run must pass and the
robot must say the same lines in the same order. The physics runs in a thread here,
so the ten runs share one process, as a chat session's tasks do.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from chatbot.nlu.pipeline import load_parser
from chatbot.nlu.understand import Parser
from chatbot.replay import replay

REPEATED = (
    Path(__file__).resolve().parents[2]
    / "transcripts"
    / "faults"
    / "lookalike_cups_told_apart_by_colour.yaml"
)
RUNS = 10


@pytest.fixture(scope="module")
def parser() -> Parser:
    return load_parser()


def test_ten_replays_pass_and_say_the_same_lines(parser: Parser) -> None:
    results = [replay(REPEATED, parser, host="thread") for _ in range(RUNS)]
    failed = [r.failures for r in results if not r.passed]
    assert not failed, f"{len(failed)} of {RUNS} runs failed: {failed[0]}"
    lines = {tuple(r.said) for r in results}
    assert len(lines) == 1, f"the runs said {len(lines)} different things: {sorted(lines)}"
