"""Fixtures shared by the NLU tests that read with the real stanza pipeline."""

from __future__ import annotations

import pytest

from chatbot.nlu.pipeline import load_parser
from chatbot.nlu.understand import Understander
from kb.lexicon import Lexicon
from kb.store import KnowledgeBase
from kb.world import load_world


@pytest.fixture(scope="module")
def understander() -> Understander:
    """The real pipeline (shipped models) with the default house's lexicon."""
    with KnowledgeBase.from_world(load_world(None)) as kb:
        lexicon = Lexicon.from_snapshot(kb.snapshot())
    return Understander(load_parser(), lexicon)
