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
