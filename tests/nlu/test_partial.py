"""Nothing of a command is silently dropped: every part is done, asked about or named back.

Read with the shipped pipeline, as a person's words reach the robot.
"""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from asp.planner import Planner
from chatbot.dialogue import Dialogue, ReplyKind
from chatbot.nlu import one_shot_frames
from chatbot.nlu.understand import Understander, Understanding
from chatbot.nlu.wording import ClarifyKind
from kb.frames import Attr, Frame, FrameError
from kb.store import KnowledgeBase
from kb.world import load_world


def _read(understander: Understander, text: str) -> Understanding:
    return understander.understand(text)


def _slots(frames: tuple[Frame, ...]) -> list[tuple[str, str | None, str | None]]:
    return [(f.action.value, f.object, f.goal) for f in frames]


def _value(frame: Frame, attr: Attr) -> object:
    return next((m.value for m in frame.modifiers if m.attr is attr), None)


@pytest.fixture
def dialogue(understander: Understander) -> Iterator[Dialogue]:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        yield Dialogue(kb, understander.parser, Planner(time_limit_s=10))


# -- lists said with commas -----------------------------------------------------------


def test_every_item_of_a_comma_list_is_a_frame(understander: Understander) -> None:
    result = _read(understander, "bring me a pepsi, an apple and a bowl")
    assert result.ok and _slots(result.frames) == [
        ("bring", "pepsi", "speaker"), ("bring", "apple", "speaker"), ("bring", "bowl", "speaker")
    ]


def test_a_list_without_and_keeps_its_last_item(understander: Understander) -> None:
    result = _read(understander, "fetch me water, beer, pepsi")
    assert [f.object for f in result.frames] == ["water", "beer", "pepsi"]


def test_each_person_of_a_comma_list_gets_the_thing(understander: Understander) -> None:
    result = _read(understander, "bring Alex, James and Mary a water")
    assert [f.goal for f in result.frames] == ["alex", "james", "mary"]


def test_the_last_item_before_a_closing_please_is_kept(understander: Understander) -> None:
    result = _read(understander, "i would like a bowl, a cup and an orange please")
    assert [f.object for f in result.frames] == ["bowl", "cup", "orange"]


def test_a_room_said_after_the_last_item_is_where_all_go(understander: Understander) -> None:
    result = _read(understander, "take a cup, a bowl, and an apple to the bedroom")
    assert [f.goal for f in result.frames] == ["bedroom", "bedroom", "bedroom"]


def test_a_thing_joined_to_a_place_is_another_thing(understander: Understander) -> None:
    text = "put the cup and the bowl in the cupboard, and the book on the bed"
    result = _read(understander, text)
    assert _slots(result.frames) == [
        ("put", "cup", "cupboard"), ("put", "bowl", "cupboard"), ("put", "book", "bed")
    ]


def test_items_split_by_semicolons_are_all_kept(understander: Understander) -> None:
    result = _read(understander, "fetch me an orange; a pepsi; a bowl")
    assert [f.object for f in result.frames] == ["orange", "pepsi", "bowl"]


def test_n_between_items_is_and(understander: Understander) -> None:
    assert [f.object for f in _read(understander, "get me a water n an apple").frames] == [
        "water", "apple"
    ]


def test_the_robot_after_a_comma_is_spoken_to(understander: Understander) -> None:
    assert _slots(_read(understander, "fetch me a pepsi, robot").frames) == [
        ("bring", "pepsi", "speaker")
    ]


def test_the_one_after_a_comma_says_the_thing_better(understander: Understander) -> None:
    result = _read(understander, "bring me the bowl, the white one")
    assert result.ok and len(result.frames) == 1
    assert _value(result.frames[0], Attr.COLOUR) == "white"


def test_the_one_said_right_after_a_thing_clashing_is_asked(understander: Understander) -> None:
    result = _read(understander, "bring me the white bowl the blue one")
    assert result.clarify is not None and result.clarify.candidates == ("white", "blue")


def test_a_place_said_again_more_exactly_is_one_place(understander: Understander) -> None:
    result = _read(understander, "put the bowl on the table, the dining table")
    assert result.ok and _slots(result.frames) == [("put", "bowl", "dining_table")]


def test_a_person_after_a_comma_at_the_end_is_spoken_to(understander: Understander) -> None:
    result = _read(understander, "bring me an apple, James")
    assert _slots(result.frames) == [("bring", "apple", "speaker")]


def test_every_room_of_a_list_is_gone_to(understander: Understander) -> None:
    result = _read(understander, "go to the bedroom, the study and the kitchen")
    assert [f.goal for f in result.frames] == ["bedroom", "study", "kitchen"]


def test_each_thing_goes_to_the_place_said_after_it(understander: Understander) -> None:
    result = _read(understander, "put the bowl on the bed and the book on the desk")
    assert _slots(result.frames) == [("put", "bowl", "bed"), ("put", "book", "desk")]


# -- counts ---------------------------------------------------------------------------


@pytest.mark.parametrize("count", ["-2", "3.5", "0x1f", "¾", "1e2", "zero", "0", "minus"])
def test_a_count_that_is_no_whole_number_is_refused_and_named(
    understander: Understander, count: str
) -> None:
    result = _read(understander, f"bring me {count} oranges")
    assert result.error is not None and f"'{count}'" in result.error


def test_a_hyphenated_count_is_read_whole(understander: Understander) -> None:
    result = _read(understander, "bring me thirty-two oranges")
    assert result.error is not None and "thirty-two is more than" in result.error


@pytest.mark.parametrize("count", ["2 or 3", "two to four", "3-5"])
def test_a_range_of_counts_is_refused_and_named(understander: Understander, count: str) -> None:
    result = _read(understander, f"give James {count} apples")
    assert result.error is not None and f"'{count}'" in result.error


def test_a_count_past_the_lexicons_digits_is_too_many(understander: Understander) -> None:
    result = _read(understander, "bring me 12345678901234567890 oranges")
    assert result.error is not None and "12345678901234567890 is more than" in result.error


# -- qualities ------------------------------------------------------------------------


def test_two_colours_of_one_thing_are_asked_about(understander: Understander) -> None:
    result = _read(understander, "bring me the green white bowl")
    assert result.clarify is not None and result.clarify.candidates == ("green", "white")
    assert _value(result.frames[0], Attr.COLOUR) is None


def test_two_words_for_one_size_are_no_clash(understander: Understander) -> None:
    result = _read(understander, "bring me the tiny small cup")
    assert result.ok and _value(result.frames[0], Attr.SIZE) == "small"


def test_the_answer_to_which_quality_sets_it(dialogue: Dialogue) -> None:
    dialogue.handle("give Mary the big small book")
    reply = dialogue.handle("the big one")
    assert reply.frames and _value(reply.frames[0], Attr.SIZE) == "big"


# -- two goals for one thing ----------------------------------------------------------


def test_one_thing_put_in_two_places_is_asked_about(understander: Understander) -> None:
    result = _read(understander, "put the remote on the bed and on the nightstand")
    clarify = result.clarify
    assert clarify is not None and clarify.kind is ClarifyKind.WHERE
    assert "the bed" in clarify.question and "the nightstand" in clarify.question
    assert clarify.question.endswith("?")


def test_one_definite_thing_for_two_people_is_asked_about(understander: Understander) -> None:
    result = _read(understander, "give the book to Alex and to James")
    assert result.clarify is not None and result.clarify.kind is ClarifyKind.WHO


def test_a_person_said_not_to_get_it_is_no_second_goal(understander: Understander) -> None:
    result = _read(understander, "give the remote to James, not to Alex")
    assert result.ok and _slots(result.frames) == [("give", "remote", "james")]


def test_one_thing_put_in_two_places_by_two_clauses_is_asked(understander: Understander) -> None:
    result = _read(understander, "put the remote on the sofa and put it on the nightstand")
    assert result.clarify is not None and result.clarify.kind is ClarifyKind.WHERE


def test_the_answer_to_which_place_is_the_goal(dialogue: Dialogue) -> None:
    dialogue.handle("put the blue book on the desk or the bed")
    reply = dialogue.handle("the bed")
    assert reply.kind is ReplyKind.PLAN and _slots(reply.frames) == [("put", "book", "bed")]


# -- contradictions -------------------------------------------------------------------


def test_a_thing_to_do_and_not_to_do_is_refused(understander: Understander) -> None:
    result = _read(understander, "bring me a water and don't bring me a water")
    assert result.error is not None and "also not to" in result.error


def test_but_not_another_thing_is_a_thing_not_to_bring(understander: Understander) -> None:
    result = _read(understander, "bring me an apple but not an orange")
    negated = [f.object for f in result.frames if _value(f, Attr.NEGATION) is True]
    assert result.ok and negated == ["orange"]


# -- words no frame uses ----------------------------------------------------------------


def test_code_is_cut_off_and_named_back(understander: Understander) -> None:
    result = _read(understander, "go to the study {drop: all} in(cup)")
    assert _slots(result.frames) == [("move", None, "study")]
    assert result.unread == ("{drop: all} in(cup)",)


def test_unknown_words_no_frame_uses_are_named_back(understander: Understander) -> None:
    assert _read(understander, "bring me a beer glorp").unread == ("glorp",)


def test_a_thing_said_in_no_frame_is_named_back(understander: Understander) -> None:
    assert _read(understander, "bring me a pepsi the remote").unread == ("remote",)


def test_a_container_word_without_of_is_a_thing(understander: Understander) -> None:
    assert _read(understander, "bring me a pepsi the cup").unread == ("cup",)


def test_a_number_that_counts_nothing_is_named_back(understander: Understander) -> None:
    assert _read(understander, "bring me a beer 4").unread == ("4",)


def test_a_sentence_no_frame_came_from_is_named_back_whole(understander: Understander) -> None:
    result = _read(understander, "bring me a beer. actually no beer")
    assert result.unread == ("actually no beer",)


def test_polite_words_are_no_leftovers(understander: Understander) -> None:
    assert _read(understander, "could you please bring me a beer now, thanks").unread == ()


def test_a_one_shot_command_with_leftovers_does_nothing(understander: Understander) -> None:
    with pytest.raises(FrameError, match="glorp"):
        one_shot_frames(_read(understander, "bring me a beer glorp"))


def test_the_chat_names_leftovers_back_with_its_reply(dialogue: Dialogue) -> None:
    reply = dialogue.handle("go to the kitchen #yolo")
    assert reply.kind is ReplyKind.PLAN and reply.text.startswith("I didn't understand '#yolo'.")
