"""What is said around a request that asks for no task of its own: a question to the
robot, a comment run on without a comma, what not to do, where the speaker is; and a
request corrected within the line."""

from __future__ import annotations

import pytest

from chatbot.nlu.asides import is_aside
from chatbot.nlu.self_corrections import corrected_apart
from chatbot.nlu.understand import Understander
from kb.frames import SPEAKER, Action, Attr


def _count(frame: object) -> int:
    modifiers = getattr(frame, "modifiers", ())
    return next((int(m.value) for m in modifiers if m.attr is Attr.NUMBER), 1)


@pytest.mark.parametrize("piece", ["do you know where the remote is?", "are you busy?",
                                   "have you got a free hand?", "any cokes in the fridge?",
                                   "where did the scissors go."])
def test_a_question_put_to_the_robot_is_an_aside(piece: str) -> None:
    assert is_aside(piece)


@pytest.mark.parametrize("piece", ["can you bring me a coke?", "could you please get the cup?"])
def test_a_request_put_as_a_question_is_no_aside(piece: str) -> None:
    assert not is_aside(piece)


def test_the_question_names_what_the_request_refers_to(understander: Understander) -> None:
    understanding = understander.understand("do you know where the remote is? bring it")
    assert [(f.action, f.object, f.goal) for f in understanding.frames] == [
        (Action.BRING, "remote", SPEAKER)]


def test_a_comment_run_on_before_a_wish_is_dropped(understander: Understander) -> None:
    understanding = understander.understand("my hands are sticky i need a towel")
    assert [f.object for f in understanding.frames] == ["towel"]


def test_what_not_to_do_before_the_command_is_dropped(understander: Understander) -> None:
    understanding = understander.understand("not the sofa, put the remote on the living room table")
    assert [(f.action, f.goal) for f in understanding.frames] == [(Action.PUT, "living_table")]


def test_where_the_speaker_is_inside_a_command_is_dropped(understander: Understander) -> None:
    understanding = understander.understand("bring me a coke im in the study")
    assert [(f.object, f.goal) for f in understanding.frames] == [("coke", SPEAKER)]


def test_a_later_sentence_of_correction_is_split_off() -> None:
    assert corrected_apart("James wants a bowl. Actually give him two bowls.") == (
        "James wants a bowl.", "give him two bowls.")


def test_more_of_the_task_is_no_correction() -> None:
    assert corrected_apart("give Mary an apple. Actually give James one too.") is None


def test_a_corrected_count_replaces_the_first(understander: Understander) -> None:
    understanding = understander.understand("James wants a bowl. Actually give him two bowls.")
    assert [(f.goal, _count(f)) for f in understanding.frames] == [("james", 2)]


def test_a_wish_after_one_taken_back_is_the_task(understander: Understander) -> None:
    understanding = understander.understand("I don't want an apple, I want an orange")
    wanted = [f.object for f in understanding.frames
              if not any(m.attr is Attr.NEGATION for m in f.modifiers)]
    assert wanted == ["orange"]


def test_whose_the_wished_thing_is_is_the_one_wishing(understander: Understander) -> None:
    understanding = understander.understand("Alex wants his cup, bring it to him")
    frame = understanding.frames[0]
    assert frame.goal == "alex" and any(
        m.attr is Attr.OWNER and m.value == "alex" for m in frame.modifiers)


def test_a_person_said_anew_after_i_mean(understander: Understander) -> None:
    frames = understander.understand("take an apple to james. sorry, I mean alex").frames
    assert [(f.object, f.goal) for f in frames] == [("apple", "alex")]


def test_a_count_said_anew_after_no(understander: Understander) -> None:
    frames = understander.understand("give Mary a cup. no, two cups").frames
    assert [(f.goal, _count(f)) for f in frames] == [("mary", 2)]


def test_a_place_said_anew_after_i_mean(understander: Understander) -> None:
    frames = understander.understand("put the cup on the table. I mean the dining table").frames
    assert [f.goal for f in frames] == ["dining_table"]


def test_two_wishes_in_one_sentence_are_two_requests(understander: Understander) -> None:
    frames = understander.understand("i'd like a coke, and james wants one too").frames
    assert [(f.object, f.goal) for f in frames] == [("coke", SPEAKER), ("coke", "james")]
