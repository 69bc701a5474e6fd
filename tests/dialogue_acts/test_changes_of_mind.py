"""A task called off and wanted again, and one part of a task said anew."""

from __future__ import annotations

from chatbot.dialogue import Dialogue
from kb.frames import Action


def test_do_take_it_after_a_cancel_resumes_the_task(dialogue: Dialogue) -> None:
    dialogue.handle("take the remote to the living room")
    dialogue.handle("whatever, don't bother")
    reply = dialogue.handle("actually no, do take it, Mary wants to watch telly")
    assert [(f.action, f.goal) for f in reply.frames] == [(Action.BRING, "living_room")]


def test_instead_with_another_thing_replaces_that_persons_part(dialogue: Dialogue) -> None:
    dialogue.handle("first go to the kitchen, then bring Mary an apple, then come back to me")
    reply = dialogue.handle("oh wait, Mary isn't hungry, bring her an orange instead")
    assert [(f.action, f.object) for f in reply.frames] == [
        (Action.MOVE, None), (Action.BRING, "orange"), (Action.MOVE, None)]


def test_while_you_are_there_is_no_place_to_ask_about(dialogue: Dialogue) -> None:
    dialogue.handle("bring me the blue book")
    reply = dialogue.handle("and bring Mary the red one since you're there")
    assert [(f.object, f.goal) for f in reply.frames][-1][1] == "mary"


def test_nothing_after_a_task_calls_it_off(dialogue: Dialogue) -> None:
    dialogue.handle("bring me an apple")
    reply = dialogue.handle("no. nothing. im fine really")
    assert reply.kind.value == "cancelled"


def test_the_one_on_the_shelf_of_the_book_there_keeps_it(dialogue: Dialogue) -> None:
    dialogue.handle("bring me the blue book")
    before = dialogue.last_frames
    reply = dialogue.handle("the one on the shelf")
    assert reply.frames == before and reply.kind.value != "question"


def test_a_thing_that_stays_where_it_is_is_no_part_of_the_task(dialogue: Dialogue) -> None:
    dialogue.handle("Take the blue book to the bedroom.")
    dialogue.handle("sorry, the other one")
    reply = dialogue.handle("the red one. Mary's stays where it is")
    assert [f.object for f in reply.frames] == ["book2"] and not reply.text.startswith("OK. OK")


def test_the_first_and_the_second_of_things_just_told(dialogue: Dialogue) -> None:
    dialogue.handle("there's a pen on the dining table, a charger on the nightstand")
    reply = dialogue.handle("get me the first one, then take the second to Alex")
    assert [(f.object, f.goal) for f in reply.frames] == [("pen", "speaker"), ("charger", "alex")]


def test_a_where_question_before_a_request_names_its_thing(dialogue: Dialogue) -> None:
    dialogue.handle("give Mary an orange")
    reply = dialogue.handle("oh and do you know where the remote is? bring it to me after")
    assert ("remote", "speaker") in [(f.object, f.goal) for f in reply.frames]


def test_take_her_one_as_well_is_one_for_her(dialogue: Dialogue) -> None:
    dialogue.handle("give James a coke")
    dialogue.handle("Lisa is in the guest room")
    reply = dialogue.handle("take her one as well")
    assert [(f.object, f.goal) for f in reply.frames][-1] == ("coke", "lisa")


def test_after_all_takes_back_a_change_of_mind(dialogue: Dialogue) -> None:
    dialogue.handle("find alex")
    dialogue.handle("never mind, find mary")
    reply = dialogue.handle("no wait, alex after all, sorry")
    assert [f.object for f in reply.frames] == ["alex"]


def test_a_task_taken_up_again_with_a_change(dialogue: Dialogue) -> None:
    dialogue.handle("Go to the bedroom.")
    dialogue.handle("stop")
    reply = dialogue.handle("ok go on then but the guest room not the bedroom")
    assert [f.goal for f in reply.frames] == ["guest_bedroom"]


def test_another_piece_named_in_answer_to_which_is_taken(dialogue: Dialogue) -> None:
    dialogue.handle("take a water to the bed")
    reply = dialogue.handle("the nightstand is better, put it there")
    assert [f.goal for f in reply.frames] == ["nightstand"]


def test_the_bed_there_is_the_bed_of_the_room_spoken_of(dialogue: Dialogue) -> None:
    dialogue.handle("go to the guest room")
    reply = dialogue.handle("put the cup on the bed there")
    assert [f.goal for f in reply.frames] == ["guest_bed"]


def test_the_main_one_picks_the_bed_in_the_main_bedroom(dialogue: Dialogue) -> None:
    dialogue.handle("put the apple on the bed")
    reply = dialogue.handle("the main one")
    assert [f.goal for f in reply.frames] == ["bed"]


def test_wait_no_the_other_one_after_a_choice_is_the_other_choice(dialogue: Dialogue) -> None:
    dialogue.handle("Put a cup on the bed.")
    dialogue.handle("the guest bed")
    reply = dialogue.handle("wait no, the other one")
    assert [f.goal for f in reply.frames] == ["bed"]


def test_a_new_command_to_which_one_replaces_the_task(dialogue: Dialogue) -> None:
    dialogue.handle("Take a cup to the bed.")
    reply = dialogue.handle("Actually, just go to the kitchen.")
    assert [(f.action, f.goal) for f in reply.frames] == [(Action.MOVE, "kitchen")]


def test_the_other_one_of_them_is_the_rest_of_them(dialogue: Dialogue) -> None:
    dialogue.handle("Pick up three cups.")
    reply = dialogue.handle("Put two of them on the dining table and bring me the other one.")
    counts = [next((int(m.value) for m in f.modifiers if m.attr.value == "number"), 1)
              for f in reply.frames]
    assert sum(counts) == 3
