"""Unknown words a slip away from one known word are read as it, and said so."""

from __future__ import annotations

from nlu_helpers import lexicon

from asp.planner import Planner
from chatbot.dialogue import Dialogue, ReplyKind
from chatbot.nlu.pipeline import Parser
from chatbot.nlu.spelling import (
    correction_text,
    english_words,
    mended_slips,
    nearest_word,
    slips_between,
)
from chatbot.nlu.understand import Understander
from kb.store import KnowledgeBase
from kb.world import load_world


def test_a_letter_left_out_is_one_slip() -> None:
    assert slips_between("nighstand", "nightstand", 2) == 1


def test_two_letters_swapped_are_one_slip() -> None:
    assert slips_between("firdge", "fridge", 2) == 1


def test_counting_stops_past_the_most_asked_for() -> None:
    assert slips_between("sofa", "bookshelf", 1) == 2


def test_a_word_one_slip_from_one_known_word_is_read_as_it() -> None:
    assert nearest_word("bookshelv", lexicon()) == "bookshelf"
    assert nearest_word("Cupbaord", lexicon()) == "cupboard"


def test_short_and_far_words_are_left_alone() -> None:
    assert nearest_word("cap", lexicon()) is None  # cup? can? too short to tell
    assert nearest_word("zorblax", lexicon()) is None


def test_the_robot_says_how_it_read_the_words() -> None:
    text = correction_text((("nighstand", "nightstand"),))
    assert text == "(I read 'nighstand' as 'nightstand'.)"


def test_the_shipped_parser_reads_a_slip_as_the_known_word(understander: Understander) -> None:
    understanding = understander.understand("bring me the book from the nighstand")
    assert understanding.text == "bring me the book from the nighstand"
    [frame] = understanding.frames
    assert frame.source == "nightstand"
    assert understanding.corrections == (("nighstand", "nightstand"),)


def test_a_slip_mended_into_something_impossible_says_both(understander: Understander) -> None:
    understanding = understander.understand("bring me a refridgerater")
    assert understanding.error is not None
    assert understanding.error.startswith("(I read 'refridgerater' as 'refrigerator'.)")
    assert "carry" in understanding.error


def test_the_plan_reply_says_how_the_robot_read_a_slip(understander: Understander) -> None:
    parser: Parser = understander.parser  # type: ignore[assignment]
    with KnowledgeBase.from_world(load_world(None)) as kb:
        dialogue = Dialogue(kb, parser, Planner())
        reply = dialogue.handle("bring me a cokee")  # no coke known: searched for at once
    assert reply.kind is ReplyKind.PLAN
    assert "(I read 'cokee' as 'coke'.)" in reply.text


def test_a_known_word_is_no_slip() -> None:
    assert nearest_word("kitchen", lexicon()) is None


def test_a_slip_in_the_head_of_a_compound_is_mended_not_dropped(
    understander: Understander,
) -> None:
    understanding = understander.understand("put the cup on the kitchen tabel")
    [frame] = understanding.frames
    assert frame.goal == "kitchen_table"  # not "kitchen", with "tabel" left over
    assert understanding.corrections == (("tabel", "table"),)


def test_the_parse_json_lists_the_words_read_as_others(understander: Understander) -> None:
    data = understander.understand("bring me a cokee").to_json()
    assert data["corrections"] == [["cokee", "coke"]]
    assert "corrections" not in understander.understand("bring me a coke").to_json()


def test_a_short_word_that_is_no_english_word_is_mended_before_parsing() -> None:
    mended, slips = mended_slips("fnid Mary and gve her an aple", lexicon())
    assert mended == "find Mary and give her an apple"
    assert slips == (("fnid", "find"), ("gve", "give"), ("aple", "apple"))


def test_a_slip_of_a_word_of_the_request_frame_is_mended() -> None:
    assert mended_slips("cna you get me teh cup", lexicon())[0] == "can you get me the cup"


def test_real_words_the_robot_has_no_use_for_stay() -> None:
    assert mended_slips("bring me a mug, a pen and a cap", lexicon())[1] == ()


def test_the_word_list_holds_no_swapped_frame_words() -> None:
    assert "teh" not in english_words() and "the" in english_words()


def test_a_slip_in_a_word_of_a_longer_name_is_mended() -> None:
    assert mended_slips("go to the livng room", lexicon())[0] == "go to the living room"
