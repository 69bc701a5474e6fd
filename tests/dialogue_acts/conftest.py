"""Fixtures shared by the dialogue tests that talk with the real stanza pipeline."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from asp.planner import Planner
from chatbot.dialogue import Dialogue
from chatbot.nlu.pipeline import load_parser
from chatbot.nlu.understand import Parser
from kb.store import KnowledgeBase
from kb.world import load_world


@pytest.fixture(scope="module")
def parser() -> Parser:
    """The shipped models, loaded once a module."""
    return load_parser()


@pytest.fixture
def dialogue(parser: Parser) -> Iterator[Dialogue]:
    """A fresh conversation on the default house, without the simulator."""
    with KnowledgeBase.from_world(load_world(None)) as kb:
        yield Dialogue(kb, parser, Planner(time_limit_s=20))
