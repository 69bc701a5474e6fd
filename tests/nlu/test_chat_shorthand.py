"""Contractions typed without their apostrophe, and hedges around where a person or
thing is, reach the parser as the words they stand for."""

from __future__ import annotations

import pytest

from chatbot.nlu.idioms import in_plain_words
from chatbot.nlu.understand import Understander
from kb.frames import Action


@pytest.mark.parametrize(
    ("typed", "plain"),
    [("im in the study", "I'm in the study"), ("Dont go", "Don't go"),
     ("theyre here", "they're here"), ("shes upstairs", "she's upstairs")],
)
def test_a_contraction_without_its_apostrophe_gets_it_back(typed: str, plain: str) -> None:
    assert in_plain_words(typed) == plain


@pytest.mark.parametrize("word", ["its", "well", "hell", "were", "shell", "ill", "wed"])
def test_a_word_that_is_also_a_contraction_is_left_as_typed(word: str) -> None:
    assert in_plain_words(f"put {word} there") == f"put {word} there"


def test_id_is_i_would_only_before_what_one_would_do() -> None:
    assert in_plain_words("id love a pear") == "I'd love a pear"
    assert in_plain_words("read the id card") == "read the id card"


def test_a_hedge_before_where_someone_is_leaves_where_they_are() -> None:
    assert in_plain_words("find Lisa, I guess she is in the study") == (
        "find Lisa, she is in the study")


def test_a_hedge_before_no_statement_stays() -> None:
    assert in_plain_words("I think so") == "I think so"


def test_might_be_says_where_to_look_as_is_does() -> None:
    assert in_plain_words("find Alex, he might be in the study") == (
        "find Alex, he is in the study")


def test_the_shipped_parser_reads_a_bare_contraction_before_a_command(
    understander: Understander,
) -> None:
    understanding = understander.understand("youre in the study, go to the dining room")
    [frame] = understanding.frames
    assert (frame.action, frame.goal) == (Action.MOVE, "dining_room")


def test_the_shipped_parser_searches_where_a_hedge_says_a_person_is(
    understander: Understander,
) -> None:
    understanding = understander.understand("go and look for Mary, I believe shes in the study")
    [frame] = understanding.frames
    assert (frame.action, frame.object, frame.source) == (Action.FIND, "mary", "study")


def test_a_greeting_before_a_request_names_nothing(understander: Understander) -> None:
    understanding = understander.understand("yo, whats up, find Alex")
    assert understanding.error is None, understanding.error
    assert not understanding.unread


def test_an_utterance_that_is_all_courtesy_reaches_the_parser_whole() -> None:
    assert in_plain_words("how's it going") == "how's it going"


@pytest.mark.parametrize(
    ("typed", "plain"),
    [("bring one orange to Mister James", "bring one orange to James"),
     ("could I trouble you for a glass of water?", "please bring me a glass of water?"),
     ("Mary gets the red book", "give Mary the red book"),
     ("can Mary have an orange", "please give Mary an orange")],
)
def test_titles_and_requests_said_of_people_read_plainly(typed: str, plain: str) -> None:
    assert in_plain_words(typed) == plain


def test_a_stretched_word_is_read_as_the_word(understander: Understander) -> None:
    understanding = understander.understand("can you bring me an apple pleeeease")
    assert understanding.ok and not understanding.unread


def test_a_known_name_with_an_s_and_no_apostrophe_is_whose(understander: Understander) -> None:
    understanding = understander.understand("put alexs cup on the desk")
    assert understanding.ok
    frame = understanding.frames[0]
    assert (frame.action, frame.goal) == (Action.PUT, "desk")
    assert any(m.attr.value == "owner" and m.value == "alex" for m in frame.modifiers)


def test_meeting_the_speaker_in_a_room_is_going_there(understander: Understander) -> None:
    understanding = understander.understand("meet me in the dining room")
    assert [(f.action, f.goal) for f in understanding.frames] == [(Action.MOVE, "dining_room")]


def test_a_poke_around_a_room_for_a_compound_kind_is_a_search(understander: Understander) -> None:
    said = "have a poke around the living room for my phone charger"
    understanding = understander.understand(said)
    assert understanding.ok and understanding.new_kinds == ("charger",)
    frames = understanding.frames
    assert [(f.action, f.source) for f in frames] == [(Action.FIND, "living_room")]


@pytest.mark.parametrize("said", ["pick up two cups at the same time",
                                  "Pick up the cup and the bowl and carry them both at once."])
def test_things_held_at_once_are_refused_for_one_hand(
    understander: Understander, said: str
) -> None:
    from asp.goals import GoalError, make_goal
    from kb.store import KnowledgeBase
    from kb.world import load_world

    understanding = understander.understand(said)
    with KnowledgeBase.from_world(load_world(None)) as kb, pytest.raises(
        GoalError, match="one hand"
    ):
        make_goal(understanding.frames, kb.snapshot())


def test_things_fetched_for_furniture_are_put_on_it(understander: Understander) -> None:
    understanding = understander.understand("fetch four cups for the dining table")
    assert [(f.action, f.goal) for f in understanding.frames] == [(Action.PUT, "dining_table")]


def test_a_wish_taken_up_by_a_get_is_brought_to_the_speaker(understander: Understander) -> None:
    understanding = understander.understand("I'd like a coke, can you get one")
    assert [(f.action, f.goal) for f in understanding.frames] == [(Action.BRING, "speaker")]
