"""A clause is read by its shape: statements, questions and chat ask nothing; imperatives,
requests, wants and needs ask for an act; a clause with no verb is a fragment."""

from __future__ import annotations

import pytest

from chatbot.dialogue_acts.knowledge_questions import knowledge_answer
from chatbot.dialogue_acts.remarks import Shape, asks_nothing, command_text, pieces_of, words_of
from chatbot.dialogue_acts.wants import request_of
from kb.lexicon import Lexicon
from kb.store import KnowledgeBase
from kb.world import load_world


@pytest.fixture(scope="module")
def lexicon() -> Lexicon:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        return Lexicon.from_snapshot(kb.snapshot())


def _shapes(text: str, lexicon: Lexicon) -> list[Shape]:
    return [p.shape for p in pieces_of(text, lexicon)]


@pytest.mark.parametrize("text", ["the vase toppled off the shelf", "Mary wandered upstairs",
                                  "James's phone buzzed", "they live in the cupboard"])
def test_a_subject_and_a_verb_no_list_has_is_a_statement(text: str, lexicon: Lexicon) -> None:
    assert _shapes(text, lexicon) == [Shape.STATEMENT]


@pytest.mark.parametrize("text", ["is it sunny", "who built you", "do you like cats"])
def test_a_question_about_the_world_or_the_robot_is_a_question(
    text: str, lexicon: Lexicon
) -> None:
    assert _shapes(text, lexicon) == [Shape.QUESTION]


@pytest.mark.parametrize("text", ["wash the dishes", "paint me a picture",
                                  "could you water the plants", "you can bring me a coke",
                                  "let's go to the kitchen"])
def test_an_imperative_or_a_request_is_a_command_whatever_its_verb(
    text: str, lexicon: Lexicon
) -> None:
    assert _shapes(text, lexicon) == [Shape.COMMAND]


def test_a_question_about_what_the_robot_can_sense_is_asked_not_told(lexicon: Lexicon) -> None:
    assert _shapes("can you hear me", lexicon) == [Shape.QUESTION]


@pytest.mark.parametrize("text", ["whoa", "my bad", "no worries at all", "makes sense"])
def test_words_said_for_themselves_ask_nothing(text: str, lexicon: Lexicon) -> None:
    assert asks_nothing(pieces_of(text, lexicon))


@pytest.mark.parametrize("text", ["a cup and a bowl", "the red one", "that one"])
def test_a_phrase_with_no_verb_is_a_fragment(text: str, lexicon: Lexicon) -> None:
    assert Shape.FRAGMENT in _shapes(text, lexicon)


def test_a_remark_beside_a_command_is_taken_off_it(lexicon: Lexicon) -> None:
    text = "I think Mary was watching TV, so try the lounge"
    assert command_text(text, pieces_of(text, lexicon)) == "so try the lounge"


def test_a_line_with_no_remark_goes_on_as_said(lexicon: Lexicon) -> None:
    text = "go to the kitchen and bring me a coke"
    assert command_text(text, pieces_of(text, lexicon)) == text


@pytest.mark.parametrize(
    ("text", "plain"),
    [("I could really go for a beer", "I want a beer"), ("some crisps would be lovely",
      "I want some crisps"), ("my mouth is so dry", "I'm thirsty"),
     ("I'm feeling a bit famished", "I'm famished")],
)
def test_a_want_or_need_in_other_words_is_put_plainly(
    text: str, plain: str, lexicon: Lexicon
) -> None:
    assert request_of(words_of(text), lexicon) == plain


def test_anothers_want_of_a_thing_is_a_thing_to_give_them(lexicon: Lexicon) -> None:
    assert request_of(words_of("James needs an apple"), lexicon) == "give james an apple"


def test_anothers_want_of_a_thing_never_heard_of_is_a_thing_to_give_them(
    lexicon: Lexicon,
) -> None:
    said = request_of(words_of("Alex could really use a cushion"), lexicon)
    assert said == "give alex a cushion"


def test_anothers_need_of_rest_or_help_is_no_thing_to_give(lexicon: Lexicon) -> None:
    assert asks_nothing(pieces_of("Mary could use a break", lexicon))


def test_anothers_want_of_no_thing_asks_nothing(lexicon: Lexicon) -> None:
    assert asks_nothing(pieces_of("she wants a word with you", lexicon))


def test_i_dont_want_anything_asks_for_nothing(lexicon: Lexicon) -> None:
    assert asks_nothing(pieces_of("I don't want anything", lexicon))


def test_a_count_is_answered_from_what_the_robot_knows(lexicon: Lexicon) -> None:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        said = knowledge_answer("how many books do you know of", kb.snapshot(), lexicon)
    assert said is not None and "3" in said and "Mary's book" in said


def test_where_a_person_is_is_answered_with_how_it_is_known(lexicon: Lexicon) -> None:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        said = knowledge_answer("is Alex in the kitchen?", kb.snapshot(), lexicon)
    assert said is not None and said.startswith("I was told") and "bedroom" in said


@pytest.mark.parametrize(("text", "asked"), [
    ("James fancies an orange", "give james an orange"),
    ("Mary's dying for a coke", "give mary a coke"),
    ("Alex craves an apple", "give alex an apple"),
])
def test_each_form_of_a_wish_is_asked_for(text: str, asked: str, lexicon: Lexicon) -> None:
    assert request_of(words_of(text), lexicon) == asked
