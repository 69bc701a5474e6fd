"""A correction naming a person of the task and a thing changes only their thing."""

from __future__ import annotations

import pytest

from chatbot.nlu.corrections import correct
from kb.frames import SPEAKER, Action, Attr, Frame, Modifier
from kb.lexicon import Lexicon
from kb.store import KnowledgeBase
from kb.world import load_world


def _a(thing: str, whom: str) -> Frame:
    return Frame(Action.BRING, object=thing, goal=whom,
                 modifiers=(Modifier(Attr.DETERMINER, thing, "indefinite"),))


TASK = (_a("beer", SPEAKER), _a("coke", "mary"), _a("coke", "alex"))


@pytest.fixture(scope="module")
def lexicon() -> Lexicon:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        return Lexicon.from_snapshot(kb.snapshot())


def test_the_thing_said_last_is_the_persons_now(lexicon: Lexicon) -> None:
    fix = correct("actually Alex doesn't do fizzy stuff, give him a water", TASK, lexicon, None)
    assert fix is not None and fix.frames is not None
    assert [(f.object, f.goal) for f in fix.frames] == [
        ("beer", SPEAKER), ("coke", "mary"), ("water", "alex")]


def test_a_person_the_task_does_not_serve_renames_as_before(lexicon: Lexicon) -> None:
    fix = correct("no, James", (_a("coke", "mary"),), lexicon, None)
    assert fix is not None and fix.frames is not None
    assert [(f.object, f.goal) for f in fix.frames] == [("coke", "james")]
