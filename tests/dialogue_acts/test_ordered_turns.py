"""A turn that opens with a word of order ("then", "after that", "secondly", "once you've
done that") adds its command after the task; "first" opens the first part."""

from __future__ import annotations

import pytest

from chatbot.dialogue import Dialogue
from chatbot.nlu.reply import ReplyKind
from kb.frames import Action, Attr


def _steps(dialogue: Dialogue, *turns: str) -> list[tuple[Action, str | None, bool]]:
    for turn in turns:
        reply = dialogue.handle(turn)
    assert reply.kind is ReplyKind.PLAN, reply.text
    return [(f.action, f.object or f.goal, f.then) for f in reply.frames]


def test_a_turn_opened_by_first_is_a_command(dialogue: Dialogue) -> None:
    assert _steps(dialogue, "First go to the kitchen.") == [(Action.MOVE, "kitchen", False)]


@pytest.mark.parametrize(
    "later",
    ["Then bring me a coke.", "after that bring me a coke", "Secondly, bring me a coke.",
     "once you've done that, bring me a coke", "when you're finished bring me a coke"],
)
def test_a_turn_opened_by_a_word_of_order_comes_after_the_task(
    dialogue: Dialogue, later: str
) -> None:
    steps = _steps(dialogue, "Go to the kitchen.", later)
    assert steps == [(Action.MOVE, "kitchen", False), (Action.BRING, "coke", True)]


def test_a_placing_verb_after_that_is_a_command_not_a_statement(dialogue: Dialogue) -> None:
    steps = _steps(dialogue, "grab a cup from the kitchen", "after that put it on the desk")
    assert steps[-1] == (Action.PUT, "cup", True)


def test_a_fragment_after_and_then_is_a_later_stop(dialogue: Dialogue) -> None:
    steps = _steps(dialogue, "Go to the living room", "and then to the bedroom")
    assert steps == [(Action.MOVE, "living_room", False), (Action.MOVE, "bedroom", True)]


def test_tasks_announced_ask_for_nothing(dialogue: Dialogue) -> None:
    steps = _steps(dialogue, "I need two things done. First, put the blue book on the desk.")
    assert steps == [(Action.PUT, "book", False)]


@pytest.mark.parametrize("first", ["But first bring me a coke.", "before that, bring me a coke"])
def test_a_turn_opened_by_first_comes_before_the_task(dialogue: Dialogue, first: str) -> None:
    steps = _steps(dialogue, "Bring Alex a towel.", first)
    assert steps == [(Action.BRING, "coke", False), (Action.BRING, "towel", True)]


def test_a_fragment_said_after_a_command_in_one_line_edits_it(dialogue: Dialogue) -> None:
    reply = dialogue.handle("bring me a beer. two actually")
    assert [m.value for f in reply.frames for m in f.modifiers if m.attr is Attr.NUMBER] == [2]


def test_a_command_said_before_a_step_is_done_before_it(dialogue: Dialogue) -> None:
    steps = _steps(dialogue, "Go to the kitchen, then come back to me.",
                   "before coming back put a cup on the dining table")
    assert steps == [(Action.MOVE, "kitchen", False), (Action.PUT, "cup", True),
                     (Action.MOVE, "speaker", True)]


def test_a_count_names_the_frame_of_its_kind(dialogue: Dialogue) -> None:
    steps = _steps(dialogue, "give Mary a towel", "and bring me a cup", "actually two towels")
    assert [s[1] for s in steps] == ["towel", "cup"]


def test_a_clause_of_the_tasks_own_step_is_when_not_a_new_step(dialogue: Dialogue) -> None:
    steps = _steps(dialogue, "bring me the red book",
                   "and after you bring it to me take mary the blue one")
    assert steps == [(Action.BRING, "book", False), (Action.BRING, "book", True)]


def test_when_you_are_somewhere_comes_after_the_task(dialogue: Dialogue) -> None:
    steps = _steps(dialogue, "Go to the kitchen.", "when you are in the kitchen, look for James")
    assert steps == [(Action.MOVE, "kitchen", False), (Action.FIND, "james", True)]


def test_but_first_after_the_task_is_done_is_a_task_of_its_own(dialogue: Dialogue) -> None:
    dialogue.handle("Bring Alex a towel.")
    dialogue.finished = dialogue.last_frames  # the robot reached the goal
    steps = _steps(dialogue, "but first go to the kitchen")
    assert steps == [(Action.MOVE, "kitchen", False)]


def test_and_then_after_the_task_is_done_does_not_do_it_again(dialogue: Dialogue) -> None:
    dialogue.handle("Go to the kitchen.")
    dialogue.finished = dialogue.last_frames
    steps = _steps(dialogue, "and then bring me a coke")
    assert steps == [(Action.BRING, "coke", False)]


def test_after_both_adds_the_command_after_the_task(dialogue: Dialogue) -> None:
    dialogue.handle("first take the remote to Mary, then bring me a coke")
    reply = dialogue.handle("and after both, go to the kitchen")
    assert [f.action for f in reply.frames] == [Action.BRING, Action.BRING, Action.MOVE]
    assert reply.frames[-1].then
