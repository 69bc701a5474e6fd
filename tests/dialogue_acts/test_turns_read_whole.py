"""Lines whose parts each do something, read with the real pipeline: an answer and a
command, a cancel and its reason, a delivery of the thing being fetched, counts kept."""

from __future__ import annotations

from chatbot.dialogue import Dialogue
from chatbot.nlu.reply import ReplyKind
from kb.frames import Action, Attr


def _objects(reply_frames: tuple) -> list[str | None]:  # type: ignore[type-arg]
    return [f.object for f in reply_frames]


def test_an_answer_then_a_command_in_one_sentence_does_both(dialogue: Dialogue) -> None:
    dialogue.handle("bring me the book")
    reply = dialogue.handle("the red one, and also bring James an apple")
    assert reply.kind is ReplyKind.PLAN
    assert [(f.object, f.goal) for f in reply.frames] == [("book2", "speaker"), ("apple", "james")]


def test_the_thing_chosen_in_an_answer_is_what_it_says_next(dialogue: Dialogue) -> None:
    dialogue.handle("pick up the blue book")
    dialogue.handle("the other one")
    reply = dialogue.handle("the red. and bring it here")
    assert {f.object for f in reply.frames} == {"book2"}


def test_a_cancel_beside_its_reason_cancels(dialogue: Dialogue) -> None:
    dialogue.handle("Could you bring James an apple and Alex an orange?")
    reply = dialogue.handle("Oh, actually, cancel the whole thing, Alex just ate.")
    assert reply.kind is ReplyKind.CANCELLED


def test_go_and_see_a_pronoun_is_finding_that_person(dialogue: Dialogue) -> None:
    dialogue.handle("Mary is in the kitchen")
    reply = dialogue.handle("go and see her")
    assert [(f.action, f.object) for f in reply.frames] == [(Action.FIND, "mary")]


def test_mine_is_my_thing_of_the_kind_named_last(dialogue: Dialogue) -> None:
    dialogue.handle("the red cup on the dining table is mine")
    reply = dialogue.handle("bring me mine")
    assert reply.kind is ReplyKind.PLAN and reply.frames[0].goal == "speaker"


def test_both_after_two_things_told_is_each_of_them(dialogue: Dialogue) -> None:
    dialogue.handle("there's a pen on the dining table and a notebook on the counter")
    reply = dialogue.handle("bring me both")
    assert sorted(str(o) for o in _objects(reply.frames)) == ["notebook", "pen"]


def test_counts_of_the_first_and_second_things_told(dialogue: Dialogue) -> None:
    dialogue.handle("The apples are on the counter, the oranges are on the fridge.")
    reply = dialogue.handle("bring alex two of the first and one of the second")
    counts = [next(m.value for m in f.modifiers if m.attr is Attr.NUMBER) for f in reply.frames]
    assert _objects(reply.frames) == ["apple", "orange"] and counts == [2, 1]


def test_while_you_are_there_adds_to_the_task(dialogue: Dialogue) -> None:
    dialogue.handle("Go to the dining room.")
    reply = dialogue.handle("While you're there, look for a bowl.")
    assert [f.action for f in reply.frames] == [Action.MOVE, Action.FIND]


def test_a_delivery_of_it_takes_the_place_of_looking_for_it(dialogue: Dialogue) -> None:
    dialogue.handle("go to the kitchen and find a bowl")
    reply = dialogue.handle("bring it to me")
    assert [f.action for f in reply.frames] == [Action.MOVE, Action.BRING]


def test_them_counts_as_many_as_the_task_was_changed_to(dialogue: Dialogue) -> None:
    dialogue.handle("put two cups on the dining table")
    dialogue.handle("no make it three")
    reply = dialogue.handle("put them on the kitchen table")
    numbers = [m.value for m in reply.frames[0].modifiers if m.attr is Attr.NUMBER]
    assert reply.frames[0].goal == "kitchen_table" and numbers == [3]


def test_the_usual_is_asked_about(dialogue: Dialogue) -> None:
    reply = dialogue.handle("bring me the usual")
    assert reply.kind is ReplyKind.QUESTION


def test_a_thing_a_remark_names_beside_a_command_is_its_it(dialogue: Dialogue) -> None:
    reply = dialogue.handle("Mary's been busy and left her book on my desk, take it back to her")
    assert [(f.object, f.goal) for f in reply.frames] == [("book", "mary")]


def test_how_said_after_a_thing_is_no_verb_of_its_own(dialogue: Dialogue) -> None:
    reply = dialogue.handle("Hold the red book and the blue book together.")
    assert reply.kind is ReplyKind.CANNOT and "one hand" in reply.text


def test_swapping_a_task_said_in_order_swaps_the_order(dialogue: Dialogue) -> None:
    dialogue.handle("first bring me an apple, then take the red book to Mary")
    reply = dialogue.handle("actually swap them, Mary's first")
    assert [f.goal for f in reply.frames] == ["mary", "speaker"] and reply.frames[1].then


def test_where_to_get_it_from_keeps_the_task(dialogue: Dialogue) -> None:
    dialogue.handle("bring me a coke")
    reply = dialogue.handle("get it from the fridge")
    assert [(f.action, f.source) for f in reply.frames] == [(Action.BRING, "fridge")]


def test_a_place_said_with_from_is_where_to_look(dialogue: Dialogue) -> None:
    dialogue.handle("can you get me some water")
    reply = dialogue.handle("from the fridge please")
    assert reply.kind is ReplyKind.ACK and "fridge" in reply.text


def test_a_question_about_her_is_about_the_woman_spoken_of(dialogue: Dialogue) -> None:
    dialogue.handle("bring Mary an orange")
    reply = dialogue.handle("is she in the bedroom?")
    assert reply.kind is ReplyKind.ACK and "Mary" in reply.text


def test_ok_to_a_plan_said_is_taken_as_it_is(dialogue: Dialogue) -> None:
    dialogue.handle("bring Mary an orange")
    assert dialogue.handle("ok").text == "OK."


def test_another_on_a_place_is_one_more_put_there(dialogue: Dialogue) -> None:
    dialogue.handle("Put a cup on the dining table")
    reply = dialogue.handle("and another on the kitchen table")
    assert [f.goal for f in reply.frames] == ["dining_table", "kitchen_table"]


def test_or_maybe_another_place_is_where_to_look_next(dialogue: Dialogue) -> None:
    dialogue.handle("find my phone")
    dialogue.handle("it's probably in the bedroom")
    assert "also look" in dialogue.handle("or maybe the living room").text


def test_things_nothing_tells_apart_are_not_asked_about(dialogue: Dialogue) -> None:
    dialogue.handle("the keys are on the counter")
    reply = dialogue.handle("bring me the key")
    assert reply.kind is ReplyKind.PLAN


def test_where_asked_during_a_task_is_answered_and_the_task_stays(dialogue: Dialogue) -> None:
    dialogue.handle("bring Mary an orange")
    reply = dialogue.handle("where is she?")
    assert reply.kind is ReplyKind.ACK and "Mary" in reply.text
    assert [f.object for f in reply.frames] == ["orange"]


def test_where_a_known_thing_is_is_answered_and_it_is_its_it(dialogue: Dialogue) -> None:
    assert "red book" in dialogue.handle("where is the red book?").text
    reply = dialogue.handle("bring it to James")
    assert [(f.object, f.goal) for f in reply.frames] == [("book2", "james")]


def test_where_a_remark_beside_the_command_says_to_look_is_looked_first(
    dialogue: Dialogue,
) -> None:
    reply = dialogue.handle("could you grab me a coke, think there's some in the fridge")
    assert reply.kind is ReplyKind.PLAN and "fridge" in reply.text
