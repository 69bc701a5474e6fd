"""Orders as people say them aloud: pieces with no verb, a thing named before the command,
chat and hedges around a request, a slip in a plural, a report of where someone left a
thing, a where-question about a thing that went missing."""

from __future__ import annotations

import pytest
from nlu_helpers import frames_of, mods, read

from chatbot.nlu.dislocation import with_topic_in_place
from chatbot.nlu.fillers import without_fillers
from chatbot.nlu.run_ons import with_commands_parted
from chatbot.nlu.understand import Understander
from chatbot.nlu.verbless_orders import with_verb_supplied


@pytest.mark.parametrize(
    ("text", "order"),
    [
        ("Robot, two cups, to Mary, quickly.", "bring two cups to Mary"),
        ("To James: a coke.", "bring a coke to James"),
        ("an apple for me thanks", "bring an apple for me"),
        ("the cups on the kitchen table please", "put the cups on the kitchen table"),
        ("Right here, robot.", "come here"),
        ("the plates belong in the cupboard", "put the plates in the cupboard"),
    ],
)
def test_a_verbless_order_gets_the_verb_its_pieces_imply(text: str, order: str) -> None:
    assert with_verb_supplied(text) == order


def test_pieces_that_name_no_recipient_or_place_get_no_verb() -> None:
    assert with_verb_supplied("a cup and a bowl and a plate, quickly") is None


def test_a_place_said_alone_is_where_to_go() -> None:
    assert with_verb_supplied("bedroom. now.") == "go to the bedroom"


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Robot, a cup, to Mary, now.", ("bring", "cup", None, "mary")),
        ("For James: two apples.", ("bring", "apple", None, "james")),
        ("a coke on the dining table please", ("put", "coke", None, "dining_table")),
        ("Here, robot!", ("move", None, None, "speaker")),
        ("the blue cup goes in the cupboard", ("put", "cup", None, "cupboard")),
    ],
)
def test_a_verbless_order_is_read_as_the_task_it_implies(
    understander: Understander, text: str, expected: tuple[object, ...]
) -> None:
    assert frames_of(understander, text) == [expected]


def test_a_statement_with_no_verb_of_an_order_is_no_order(understander: Understander) -> None:
    assert read(understander, "Mary is in the kitchen").frames == ()


@pytest.mark.parametrize(
    ("text", "plain"),
    [
        ("the blue cup, take it to the kitchen", "take the blue cup to the kitchen"),
        ("My keys, find them please", "find my keys please"),
        ("The cup is on the table, bring it to me", "The cup is on the table, bring it to me"),
    ],
)
def test_a_thing_named_before_the_command_stands_where_its_pronoun_is(
    text: str, plain: str
) -> None:
    assert with_topic_in_place(text) == plain


def test_a_thing_named_before_the_command_is_what_it_acts_on(
    understander: Understander,
) -> None:
    text = "the small green cup, give it to Mary"
    assert frames_of(understander, text) == [("give", "cup", None, "mary")]


@pytest.mark.parametrize(
    ("text", "plain"),
    [
        ("Hello! Hope you are doing fine :) Can you find James?", "Can you find James?"),
        ("would you perhaps bring me a cup", "would you bring me a cup"),
        ("I hope you had a nice day. Bring me a coke ;)", "Bring me a coke"),
    ],
)
def test_well_wishing_faces_and_hedges_ask_nothing(text: str, plain: str) -> None:
    assert without_fillers(text).strip() == plain


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("could you perhaps take a cup to James?", ("bring", "cup", None, "james")),
        ("check if you can find an apple in the kitchen", ("find", "apple", "kitchen", None)),
        ("where did the remote go?", ("find", "remote", None, None)),
        ("where did I leave my cup", ("find", "cup", None, None)),
        ("nip a coke across to Mary", ("bring", "coke", None, "mary")),
    ],
)
def test_requests_in_chat_words_are_read_as_the_request(
    understander: Understander, text: str, expected: tuple[object, ...]
) -> None:
    understanding = read(understander, text)
    assert understanding.ok and understanding.unread == (), understanding.to_json()
    assert frames_of(understander, text) == [expected]


def test_a_slip_in_a_plural_is_read_as_the_plural(understander: Understander) -> None:
    understanding = read(understander, "bring me three bananna")
    assert understanding.ok
    assert read(understander, "bring me three bannanas").corrections == (("bannanas", "bananas"),)


def test_a_number_before_an_unknown_kind_is_no_part_of_its_name(
    understander: Understander,
) -> None:
    assert frames_of(understander, "put four towels on the sofa") == [
        ("put", "towel", None, "sofa")
    ]


def test_a_wished_for_thing_on_furniture_is_put_there_whatever_follows(
    understander: Understander,
) -> None:
    text = "I need three cups on the kitchen table for the guests"
    assert frames_of(understander, text) == [("put", "cup", None, "kitchen_table")]


def test_a_report_of_where_someone_left_a_thing_is_where_to_get_it(
    understander: Understander,
) -> None:
    understanding = read(understander, "James left his cup on the sofa, bring it to him")
    assert understanding.ok, understanding.to_json()
    (frame,) = understanding.frames
    assert (frame.action.value, frame.object, frame.source, frame.goal) == (
        "bring", "cup", "sofa", "james")
    assert ("owner", "cup", "james") in mods(frame)


def test_a_lower_case_name_after_my_friend_is_a_name(understander: Understander) -> None:
    text = "my cousin ben is in the kitchen, give him a cup"
    assert frames_of(understander, text) == [
        ("find", "ben", "kitchen", None), ("give", "cup", None, "ben")
    ]


def test_a_request_naming_only_the_speaker_asks_what(understander: Understander) -> None:
    understanding = read(understander, "could you fetch me")
    assert understanding.clarify is not None and understanding.error is None


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("James seems a bit hungry.", ("bring", "food", None, "james")),
        ("Mary is getting thirsty", ("bring", "drink", None, "mary")),
        ("I feel peckish", ("bring", "snack", None, "speaker")),
    ],
)
def test_a_need_seen_in_someone_is_met_for_them(
    understander: Understander, text: str, expected: tuple[object, ...]
) -> None:
    assert frames_of(understander, text) == [expected]


@pytest.mark.parametrize(
    "text",
    ["fetch me a cup, any cup", "bring me an apple, any apple will do",
     "bring me a bowl, it doesn't matter which"],
)
def test_the_choice_left_open_is_one_thing(understander: Understander, text: str) -> None:
    (frame,) = read(understander, text).frames
    assert ("number", frame.object, 2) not in mods(frame)


def test_go_wait_at_a_place_is_a_move_there(understander: Understander) -> None:
    assert frames_of(understander, "go wait by the fridge") == [("move", None, None, "fridge")]


@pytest.mark.parametrize(
    ("text", "plain"),
    [
        ("go to the study grab the red book and bring it to me",
         "go to the study, grab the red book and bring it to me"),
        ("head to the kitchen find mary", "head to the kitchen, find mary"),
        ("don't take the cup", "don't take the cup"),
        ("could you help James find the remote", "could you help James find the remote"),
        ("go to the kitchen and get me a coke", "go to the kitchen and get me a coke"),
        ("go to the study then the kitchen then come back",
         "go to the study then to the kitchen then come back"),
        ("give James two cups and Mary one", "give James two cups and give Mary one cups"),
    ],
)
def test_commands_typed_in_a_row_are_parted(text: str, plain: str) -> None:
    assert with_commands_parted(text) == plain


def test_a_run_on_command_is_read_as_its_commands(understander: Understander) -> None:
    assert frames_of(understander, "go to the study grab a book and give it to Mary") == [
        ("move", None, None, "study"), ("get", "book", None, None),
        ("give", "book", None, "mary"),
    ]


def test_a_second_person_said_with_only_a_count_gets_the_same_thing(
    understander: Understander,
) -> None:
    assert frames_of(understander, "hand Mary one apple and James three") == [
        ("give", "apple", None, "mary"), ("give", "apple", None, "james")
    ]


def test_a_wished_thing_of_a_new_kind_is_what_one_stands_for(
    understander: Understander,
) -> None:
    understanding = read(understander, "I need a stapler, can you bring one")
    assert understanding.ok, understanding.to_json()
    assert [(f.action.value, f.object) for f in understanding.frames] == [("bring", "stapler")]
    assert understanding.new_kinds == ("stapler",)


def test_a_wish_joined_to_a_statement_is_taken_up(understander: Understander) -> None:
    text = "I'm on the sofa and I want a beer, bring one over"
    assert frames_of(understander, text) == [("bring", "beer", None, "speaker")]


@pytest.mark.parametrize(
    "text",
    ["there's a cup on the sofa", "sorry, the other one on the desk", "the blue one for Mary"],
)
def test_statements_and_corrections_get_no_verb(text: str) -> None:
    assert with_verb_supplied(text) is None


def test_a_kind_never_heard_of_is_no_verbless_order(understander: Understander) -> None:
    assert read(understander, "sing for me").error is not None


@pytest.mark.parametrize(
    "text",
    ["bring my cousin Ben a cup", "bring a cup to my cousin Ben", "my cousin Ben wants a cup"],
)
def test_who_a_person_is_to_the_speaker_is_said_of_them(
    understander: Understander, text: str
) -> None:
    understanding = read(understander, text)
    assert [(f.action.value, f.object, f.goal) for f in understanding.frames] == [
        ("bring", "cup", "ben")
    ]
    assert understanding.unread == ()


def test_a_word_for_a_person_is_never_a_new_kind_of_thing(understander: Understander) -> None:
    assert not read(understander, "give my neighbour a cup").new_kinds


def test_an_orange_read_as_a_colour_with_its_own_article_is_the_fruit(
    understander: Understander,
) -> None:
    text = "I'm in the study and I could go for an orange right now, bring one over"
    assert frames_of(understander, text) == [("bring", "orange", None, "speaker")]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Lisa's in the study, bring her a cup",
         [("find", "lisa", "study", None), ("bring", "cup", None, "lisa")]),
        ("could u fetch me somethin to eat", [("bring", "food", None, "speaker")]),
        ("I could murder a beer", [("bring", "beer", None, "speaker")]),
        ("First of all, find Mary. Then bring me a cup.",
         [("find", "mary", None, None), ("bring", "cup", None, "speaker")]),
        ("Put the cup on the desk, if you please.", [("put", "cup", None, "desk")]),
        ("put a cup on the round table in the kitchen", [("put", "cup", None, "kitchen_table")]),
    ],
)
def test_chat_and_formal_words_around_an_order_are_read_as_it(
    understander: Understander, text: str, expected: list[tuple[object, ...]]
) -> None:
    assert frames_of(understander, text) == expected


def test_a_thing_and_here_said_apart_is_a_thing_to_bring_here() -> None:
    assert with_verb_supplied("Orange. Here. Now.") == "bring Orange here"
