"""A verbless addition to the task is said with the task's verb and recipient, so its
owners and new kinds are read as a command ("and my own cup too"); and a lead-in said
apart ("After that, go to the hall") still makes a command more of the task."""

from __future__ import annotations

import pytest

from chatbot.dialogue_acts.ellipsis import with_task_verb
from chatbot.dialogue_acts.remarks import command_text, pieces_of
from chatbot.nlu.checks import extends_task, says_then_first
from kb.frames import SPEAKER, Action, Frame
from kb.lexicon import Lexicon
from kb.store import KnowledgeBase
from kb.world import load_world


@pytest.fixture(scope="module")
def lexicon() -> Lexicon:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        return Lexicon.from_snapshot(kb.snapshot())


BRING_ME_A_CUP = (Frame(Action.BRING, "robot", "cup", None, SPEAKER),)
BRING_MARY_A_BLANKET = (Frame(Action.BRING, "robot", "blanket", None, "mary"),)
PUT_A_CUP_ON_THE_TABLE = (Frame(Action.PUT, "robot", "cup", None, "dining_table"),)


@pytest.mark.parametrize(("task", "said", "meant"), [
    (BRING_ME_A_CUP, "and my own cup too", "and bring me my cup"),
    (BRING_MARY_A_BLANKET, "and a cushion for her as well", "and bring a cushion for her"),
    (BRING_MARY_A_BLANKET, "oh and a towel too", "and bring mary a towel"),
    (PUT_A_CUP_ON_THE_TABLE, "and a plate too", "and put a plate on the dining table"),
])
def test_an_addition_gets_the_task_verb_and_recipient(
    task: tuple[Frame, ...], said: str, meant: str, lexicon: Lexicon
) -> None:
    assert with_task_verb(said, task, lexicon) == meant


def test_an_addition_with_its_own_verb_is_left_as_said(lexicon: Lexicon) -> None:
    assert with_task_verb("and fetch a towel too", BRING_ME_A_CUP, lexicon) is None


def test_a_task_with_nothing_to_bring_gives_no_verb(lexicon: Lexicon) -> None:
    going = (Frame(Action.MOVE, "robot", None, None, "kitchen"),)
    assert with_task_verb("and a towel too", going, lexicon) is None


@pytest.mark.parametrize("said", ["After that, go to the guest bedroom.",
                                  "Then, come back to me.", "oh, and then go to the hall"])
def test_a_lead_in_said_apart_keeps_the_command_after_the_task(
    said: str, lexicon: Lexicon
) -> None:
    asked = command_text(said, pieces_of(said, lexicon))
    assert extends_task(asked) and says_then_first(asked), asked


def test_ok_then_is_in_that_case_not_after_the_task() -> None:
    assert not extends_task("ok then bring me a coke")


def test_oh_and_adds_to_the_task() -> None:
    assert extends_task("oh and bring Mary a coke") and not says_then_first("oh and a coke")
