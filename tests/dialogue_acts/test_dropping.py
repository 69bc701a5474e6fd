"""Dropping one part of the task ("forget the coke") keeps the rest of it."""

from __future__ import annotations

from chatbot.dialogue_acts.dropping import dropping_of, frames_about
from kb.frames import Action, Frame
from kb.lexicon import Lexicon
from kb.store import KnowledgeBase
from kb.world import load_world

TASK = (Frame(Action.BRING, object="coke"), Frame(Action.BRING, object="pepsi"))


def test_forget_names_what_to_drop() -> None:
    found = dropping_of("Actually forget the coke.")
    assert found is not None and (found.what, found.rest) == ("coke", "")


def test_what_is_said_after_the_drop_is_kept() -> None:
    found = dropping_of("Cancel the beer, just do the cup.")
    assert found is not None and (found.what, found.rest) == ("beer", "do the cup")


def test_forget_it_drops_no_part() -> None:
    assert dropping_of("forget it") is None


def test_the_frames_about_the_thing_named_are_dropped() -> None:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        snapshot = kb.snapshot()
        gone = frames_about("coke", TASK, Lexicon.from_snapshot(snapshot), snapshot)
    assert gone == (TASK[0],)
