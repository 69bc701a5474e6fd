"""A correction that sets the thing apart from the one the task means: "no, the other
one", "the other one on the shelf", "the one on the desk"; "instead" replaces only the
part about the same thing; "I'll get it myself" calls the task off."""

from __future__ import annotations

from chatbot.dialogue import Dialogue
from chatbot.nlu.reply import ReplyKind


def _objects(dialogue: Dialogue, *turns: str) -> list[str | None]:
    for turn in turns:
        reply = dialogue.handle(turn)
    assert reply.kind is ReplyKind.PLAN, reply.text
    return [f.object for f in reply.frames]


def test_the_other_one_of_two_left_is_asked_about(dialogue: Dialogue) -> None:
    dialogue.handle("bring me the blue book")
    reply = dialogue.handle("no, the other one")
    assert reply.kind is ReplyKind.QUESTION and set(reply.choices) == {"book2", "marys_book"}


def test_the_other_one_at_a_place_is_the_one_there(dialogue: Dialogue) -> None:
    assert _objects(dialogue, "bring me the blue book", "sorry, the other one on the shelf") == [
        "book2"
    ]


def test_the_one_at_a_place_answers_which(dialogue: Dialogue) -> None:
    assert _objects(dialogue, "bring me the book", "the one on the desk") == ["marys_book"]


def test_no_other_one_known_is_said(dialogue: Dialogue) -> None:
    dialogue.handle("bring me the red cup")
    assert dialogue.handle("no, the other one").kind is ReplyKind.CANNOT


def test_instead_replaces_only_the_part_about_that_thing(dialogue: Dialogue) -> None:
    dialogue.handle("bring me the red book")
    dialogue.handle("and the blue one as well")
    reply = dialogue.handle("put the blue one on the desk instead")
    assert [(f.action.value, f.goal) for f in reply.frames] == [("bring", "speaker"),
                                                                ("put", "desk")]


def test_doing_it_oneself_calls_the_task_off(dialogue: Dialogue) -> None:
    dialogue.handle("Bring me three apples")
    reply = dialogue.handle("on second thoughts I'll go and get them myself")
    assert reply.kind is ReplyKind.CANCELLED


def test_the_word_before_one_names_the_place_of_that_kind(dialogue: Dialogue) -> None:
    dialogue.handle("put an apple on the bed")
    reply = dialogue.handle("the guest one")
    assert [f.goal for f in reply.frames] == ["guest_bed"]


def test_an_answer_and_a_command_in_one_line_are_taken_in_turn(dialogue: Dialogue) -> None:
    dialogue.handle("Give Alex something.")
    reply = dialogue.handle("A coke. Oh and bring me an apple while you're at it.")
    assert [(f.object, f.goal) for f in reply.frames] == [("coke", "alex"), ("apple", "speaker")]


def test_a_pronoun_before_anothers_thing_is_someone_else(dialogue: Dialogue) -> None:
    dialogue.handle("Lisa's in the kitchen and Mary's in the bedroom.")
    dialogue.handle("Find Lisa.")
    reply = dialogue.handle("Then bring her Mary's book.")
    assert reply.frames[-1].goal not in ("mary", "speaker")


def test_the_first_one_is_the_thing_of_the_tasks_first_part(dialogue: Dialogue) -> None:
    dialogue.handle("Bring me a cup and a bowl.")
    reply = dialogue.handle("put the first one on the desk instead")
    assert [(f.action.value, f.object) for f in reply.frames] == [("put", "cup"),
                                                                  ("bring", "bowl")]


def test_all_of_them_are_every_thing_of_the_task(dialogue: Dialogue) -> None:
    dialogue.handle("take two cups to the living room")
    dialogue.handle("and two bowls")
    reply = dialogue.handle("put all of them on the sofa")
    assert [(f.object, f.goal) for f in reply.frames] == [("cup", "sofa"), ("bowl", "sofa")]


def test_a_possessive_after_a_verb_is_that_persons_thing(dialogue: Dialogue) -> None:
    dialogue.handle("The red book is mine, the blue one is James's.")
    reply = dialogue.handle("take his to him")
    assert [(f.object, f.goal) for f in reply.frames] == [("book", "james")]


def test_a_place_said_of_furniture_picks_it_not_a_second_place(dialogue: Dialogue) -> None:
    dialogue.handle("Put Mary's book on the nightstand.")
    reply = dialogue.handle("Not the nightstand, the bed in the bedroom.")
    assert [f.goal for f in reply.frames] == ["bed"]


def test_a_new_person_living_here_is_who_she_is(dialogue: Dialogue) -> None:
    dialogue.handle("Lisa lives here too, she's in the guest room right now.")
    reply = dialogue.handle("Give her Mary's book.")
    assert [f.goal for f in reply.frames] == ["lisa"]


def test_the_other_one_in_a_command_is_the_other_of_those_at_the_source(
    dialogue: Dialogue,
) -> None:
    dialogue.handle("Bring both books from the shelf to me.")
    dialogue.handle("No, just the red one.")
    reply = dialogue.handle("and put the other one on the desk")
    put = [f for f in reply.frames if f.goal == "desk"]
    assert [(f.object, [m.value for m in f.modifiers if m.attr.value == "colour"])
            for f in put] in ([("book1", [])], [("book", ["blue"])])


def test_another_in_a_command_adds_to_the_task(dialogue: Dialogue) -> None:
    dialogue.handle("Bring James the beer and me a coke.")
    reply = dialogue.handle("actually give another coke to Mary")
    assert [f.goal for f in reply.frames] == ["james", "speaker", "mary"]


def test_and_the_other_to_someone_is_the_other_told_of(dialogue: Dialogue) -> None:
    dialogue.handle("there are two mugs on the counter, a red one and a blue one")
    dialogue.handle("bring me the blue one")
    reply = dialogue.handle("and the other to Alex")
    assert [(f.goal, [m.value for m in f.modifiers if m.attr.value == "colour"])
            for f in reply.frames] == [("speaker", ["blue"]), ("alex", ["red"])]


def test_swap_them_of_two_things_of_a_kind_swaps_where_they_go(dialogue: Dialogue) -> None:
    dialogue.handle("take the blue book to Mary")
    dialogue.handle("and the red one to James")
    reply = dialogue.handle("swap them")
    assert [f.goal for f in reply.frames] == ["james", "mary"]
