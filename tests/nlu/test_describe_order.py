"""The robot's reply says parts of a task in the order the person said them."""

from __future__ import annotations

from chatbot.nlu.describe import describe_frames
from kb.frames import SPEAKER, Action, Attr, Frame, Modifier
from kb.snapshot import Entity


def test_parts_said_in_order_are_said_with_then() -> None:
    frames = [Frame(Action.MOVE, goal="kitchen"), Frame(Action.MOVE, goal=SPEAKER, then=True)]
    assert describe_frames(frames, {}) == "go to a kitchen, then come to you"  # (no house)


def test_parts_in_no_order_are_said_with_and() -> None:
    frames = [Frame(Action.BRING, object="coke", goal=SPEAKER),
              Frame(Action.BRING, object="beer", goal=SPEAKER)]
    assert describe_frames(frames, {}) == "bring you a coke and bring you a beer"


def test_a_thing_of_the_recipients_own_is_theirs_by_a_pronoun() -> None:
    entities = {"mary": Entity("mary", "female", "Mary")}
    frame = Frame(Action.GIVE, object="cup", goal="mary",
                  modifiers=(Modifier(Attr.OWNER, "cup", "mary"),))
    assert describe_frames((frame,), entities) == "give Mary her cup"
