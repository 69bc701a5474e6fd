"""More of the task said briefly: someone else too, a thing too, a thing in its glass."""

from __future__ import annotations

from chatbot.dialogue import Dialogue
from kb.frames import Action


def test_a_person_said_after_the_thing_gets_one_too(dialogue: Dialogue) -> None:
    dialogue.handle("Mary is in the kitchen")
    reply = dialogue.handle("bring her an apple, and James as well")
    assert [(f.action, f.object, f.goal) for f in reply.frames] == [
        (Action.BRING, "apple", "mary"), (Action.BRING, "apple", "james")]


def test_take_that_too_goes_to_the_person_the_task_serves(dialogue: Dialogue) -> None:
    dialogue.handle("take the remote to James")
    reply = dialogue.handle("take the cup too")
    assert [(f.action, f.goal) for f in reply.frames] == [
        (Action.BRING, "james"), (Action.BRING, "james")]


def test_a_thing_said_too_with_its_own_recipient_keeps_it(dialogue: Dialogue) -> None:
    dialogue.handle("take the remote to James")
    reply = dialogue.handle("and bring me a cup too")
    assert [f.goal for f in reply.frames][-1] == "speaker"


def test_a_glass_of_water_added_is_the_water(dialogue: Dialogue) -> None:
    dialogue.handle("bring Mary a towel")
    reply = dialogue.handle("and a glass of water for her too")
    assert [f.object for f in reply.frames] == ["towel", "water"]


def test_his_after_a_verb_and_a_person_is_his_thing(dialogue: Dialogue) -> None:
    dialogue.handle("the green cup is Alex's and the red one is mine")
    dialogue.handle("bring me my cup")
    reply = dialogue.handle("and take Alex his")
    assert [(f.action, f.goal) for f in reply.frames][-1] == (Action.BRING, "alex")
    assert any(m.value == "alex" for m in reply.frames[-1].modifiers)


def test_the_same_number_of_another_thing_is_as_many(dialogue: Dialogue) -> None:
    dialogue.handle("put 3 bowls on the dining table")
    reply = dialogue.handle("and the same number of cups")
    counts = [next(m.value for m in f.modifiers if m.attr.value == "number") for f in reply.frames]
    assert [f.object for f in reply.frames] == ["bowl", "cup"] and counts == [3, 3]


def test_just_one_for_me_is_fewer_for_me(dialogue: Dialogue) -> None:
    dialogue.handle("take an orange to Alex")
    dialogue.handle("and two for me")
    reply = dialogue.handle("just one for me")
    mine = [f for f in reply.frames if f.goal == "speaker"]
    assert len(mine) == 1 and not any(m.attr.value == "number" for m in mine[0].modifiers)


def test_forget_someone_and_give_it_to_another(dialogue: Dialogue) -> None:
    dialogue.handle("take a coke to Lisa")
    reply = dialogue.handle("forget Lisa, give it to James")
    assert [(f.object, f.goal) for f in reply.frames] == [("coke", "james")]


def test_or_another_kind_leaves_the_choice_open(dialogue: Dialogue) -> None:
    dialogue.handle("bring Mary an apple")
    reply = dialogue.handle("or an orange, either is fine")
    assert [(f.object, f.goal) for f in reply.frames] == [("fruit", "mary")]


def test_whoever_is_in_a_room_is_the_one_person_known_there(dialogue: Dialogue) -> None:
    dialogue.handle("James is in the guest bedroom")
    reply = dialogue.handle("bring whoever is in the guest bedroom a coke")
    assert [(f.object, f.goal) for f in reply.frames] == [("coke", "james")]


def test_whoever_is_in_a_room_of_two_people_stays_unknown(dialogue: Dialogue) -> None:
    dialogue.handle("James and Mary are in the guest bedroom")
    reply = dialogue.handle("bring whoever is in the guest bedroom a coke")
    assert all(f.goal != "james" and f.goal != "mary" for f in reply.frames)


def test_which_beds_are_there_names_them_with_their_rooms(dialogue: Dialogue) -> None:
    reply = dialogue.handle("which beds are there?")
    assert reply.text == "There are 2 beds: the bed in the bedroom and the guest bed."


def test_chuck_it_on_the_bed_is_a_put(dialogue: Dialogue) -> None:
    reply = dialogue.handle("chuck the remote on the sofa")
    assert [(f.action, f.goal) for f in reply.frames] == [(Action.PUT, "sofa")]


def test_someone_wants_theirs_too_is_their_thing_of_that_kind(dialogue: Dialogue) -> None:
    dialogue.handle("bring me the red book")
    reply = dialogue.handle("oh and Mary wants hers too")
    last = reply.frames[-1]
    assert (last.object, last.goal) == ("book", "mary")
    assert any(m.attr.value == "owner" and m.value == "mary" for m in last.modifiers)
