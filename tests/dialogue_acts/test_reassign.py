"""A part of the task given to another person by naming its thing ("the apple goes to
Alex"); a person said to be with another is where they are too."""

from __future__ import annotations

from chatbot.dialogue import Dialogue
from chatbot.nlu.reply import ReplyKind


def test_the_thing_said_goes_to_the_person_said(dialogue: Dialogue) -> None:
    dialogue.handle("bring me a coke and a beer")
    reply = dialogue.handle("the beer is for Mary")
    assert reply.kind is ReplyKind.PLAN
    assert [(f.object, f.goal) for f in reply.frames] == [("coke", "speaker"), ("beer", "mary")]


def test_a_person_with_another_is_a_referent_there(dialogue: Dialogue) -> None:
    reply = dialogue.handle("Mary is in the kitchen with James, bring him an apple")
    assert [(f.object, f.goal) for f in reply.frames] == [("apple", "james")]


def test_a_thing_gone_missing_is_searched_for(dialogue: Dialogue) -> None:
    reply = dialogue.handle("my phone's gone missing again")
    assert reply.kind is ReplyKind.PLAN and reply.frames[0].object == "phone"


def test_two_things_next_to_the_tasks_go_where_they_go(dialogue: Dialogue) -> None:
    dialogue.handle("put two bowls on the kitchen table")
    reply = dialogue.handle("and two cups next to them")
    assert [(f.object, f.goal) for f in reply.frames] == [("bowl", "kitchen_table"),
                                                          ("cup", "kitchen_table")]


def test_a_taste_said_of_a_person_is_a_quality_of_their_part(dialogue: Dialogue) -> None:
    dialogue.handle("bring Alex an orange and Mary an apple")
    reply = dialogue.handle("he likes the small ones")
    sizes = {f.goal: [m.value for m in f.modifiers if m.attr.value == "size"] for f in reply.frames}
    assert sizes == {"alex": ["small"], "mary": []}


def test_a_plural_of_its_own_is_its_own_kind(dialogue: Dialogue) -> None:
    dialogue.handle("Mary's glasses are on the nightstand.")
    reply = dialogue.handle("Take them to her.")
    assert [(f.object, f.goal) for f in reply.frames] == [("glasses", "mary")]


def test_a_thing_said_fine_after_a_change_is_the_thing_again(dialogue: Dialogue) -> None:
    dialogue.handle("could u get me water")
    dialogue.handle("wait no, juice")
    reply = dialogue.handle("ugh nvm water's fine")
    assert [f.object for f in reply.frames] == ["water"]


def test_a_preference_said_of_a_person_changes_their_thing(dialogue: Dialogue) -> None:
    dialogue.handle("give Mary a coke")
    reply = dialogue.handle("oh and she prefers pepsi, swap it")
    assert [(f.object, f.goal) for f in reply.frames] == [("pepsi", "mary")]


def test_wanting_it_after_all_brings_back_the_task_called_off(dialogue: Dialogue) -> None:
    dialogue.handle("bring me a beer")
    dialogue.handle("no, cancel")
    assert dialogue.handle("actually yeah, I do want it").kind is ReplyKind.PLAN


def test_calling_it_all_off_at_the_end_of_a_line_cancels(dialogue: Dialogue) -> None:
    dialogue.handle("Bring Mary her book and take a cup to the kitchen.")
    assert dialogue.handle("Actually the book can wait too, cancel it all.").kind is (
        ReplyKind.CANCELLED
    )


def test_a_quality_said_with_and_tells_the_things_better(dialogue: Dialogue) -> None:
    dialogue.handle("fetch two apples for mary")
    reply = dialogue.handle("and green ones if u can find them")
    assert [(f.object, f.goal) for f in reply.frames] == [("apple", "mary")]


def test_a_thing_described_after_a_comma_is_that_thing(dialogue: Dialogue) -> None:
    dialogue.handle("give Mary an apple")
    reply = dialogue.handle("and then bring her a cup as well, a small one")
    cups = [f for f in reply.frames if f.object == "cup"]
    assert len(cups) == 1 and [m.value for m in cups[0].modifiers if m.attr.value == "size"] == [
        "small"
    ]


def test_more_things_said_after_a_fact_are_facts_too(dialogue: Dialogue) -> None:
    dialogue.handle("there's a blanket on the sofa")
    reply = dialogue.handle("and a pillow on the guest bed")
    assert reply.kind is ReplyKind.ACK and "pillow" in reply.text


def test_a_part_said_not_to_do_is_dropped_for_the_one_said_instead(dialogue: Dialogue) -> None:
    dialogue.handle("Put Mary's book on the nightstand, then come to me.")
    reply = dialogue.handle("And don't come to me after, go to Alex.")
    assert [f.goal for f in reply.frames] == ["nightstand", "alex"]


def test_a_pronoun_for_no_one_spoken_of_is_asked_about(dialogue: Dialogue) -> None:
    dialogue.handle("bring me a pepsi please")
    assert dialogue.handle("her too").kind is ReplyKind.QUESTION
    reply = dialogue.handle("Mary I mean")
    assert [f.goal for f in reply.frames] == ["speaker", "mary"]


def test_a_person_pronoun_is_never_where_a_thing_is(dialogue: Dialogue) -> None:
    dialogue.handle("give Mary a pepsi")
    reply = dialogue.handle("she is on the sofa")
    assert "Mary" in reply.text and "pepsi" not in reply.text


def test_taking_it_to_the_recipients_room_is_the_same_delivery(dialogue: Dialogue) -> None:
    dialogue.handle("Alex wants the blue book.")
    reply = dialogue.handle("He is in the bedroom, take it there.")
    assert [(f.object, f.goal) for f in reply.frames] == [("book", "alex")]
