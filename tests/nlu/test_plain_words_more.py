"""Words people use that the models were not shown: a pair, the whole house, asking for a
thing, the robot called as a sentence, slips, order words hung on a verb."""

from __future__ import annotations

import pytest

from chatbot.nlu.understand import Understander
from kb.frames import SPEAKER, Action, Attr


def _count(frame: object) -> int:
    modifiers = getattr(frame, "modifiers", ())
    return next((int(m.value) for m in modifiers if m.attr is Attr.NUMBER), 1)


def test_a_pair_of_things_that_come_in_pairs_is_one(understander: Understander) -> None:
    frame = understander.understand("bring alex a pair of socks").frames[0]
    assert _count(frame) == 1


def test_a_pair_of_other_things_is_two(understander: Understander) -> None:
    frame = understander.understand("a pair of apples for Alex please").frames[0]
    assert _count(frame) == 2


def test_searching_the_house_for_someone_is_finding_them(understander: Understander) -> None:
    frames = understander.understand("search the house for james").frames
    assert [(f.action, f.object) for f in frames] == [(Action.FIND, "james")]


@pytest.mark.parametrize("text", ["Mary's been asking for her book all morning",
                                  "Mary keeps asking for a coke"])
def test_asking_for_a_thing_is_wishing_for_it(understander: Understander, text: str) -> None:
    frames = understander.understand(text).frames
    assert [f.goal for f in frames] == ["mary"]


def test_the_robot_called_and_a_thing_wanted_now(understander: Understander) -> None:
    frames = understander.understand("robot. water. now.").frames
    assert [(f.object, f.goal) for f in frames] == [("water", SPEAKER)]


def test_a_room_wanted_now_is_still_a_move(understander: Understander) -> None:
    frames = understander.understand("bedroom. now.").frames
    assert [(f.action, f.goal) for f in frames] == [(Action.MOVE, "bedroom")]


def test_a_slip_of_want_and_of_a_plural(understander: Understander) -> None:
    frames = understander.understand("i wnat 3 appls").frames
    assert [(f.object, _count(f)) for f in frames] == [("apple", 3)]


def test_first_hung_on_the_first_verb_is_order_not_a_thing(understander: Understander) -> None:
    understanding = understander.understand(
        "go to the guest room first and then look for Lisa there")
    assert understanding.error is None


def test_the_bed_there_is_the_bed_of_the_room_said(understander: Understander) -> None:
    frames = understander.understand(
        "take the book to the guest room and put it on the bed there").frames
    assert any(f.action is Action.PUT and f.goal == "guest_bed" for f in frames)


def test_from_it_is_the_place_said_before(understander: Understander) -> None:
    frames = understander.understand("Can you reach the counter? Get me an orange from it.").frames
    assert [(f.object, f.source) for f in frames if f.object] == [("orange", "counter")]


def test_a_share_for_someone_else_is_theirs(understander: Understander) -> None:
    frames = understander.understand("bring me an apple and one for Mary").frames
    assert [(f.goal, _count(f)) for f in frames] == [(SPEAKER, 1), ("mary", 1)]


def test_a_share_said_after_the_persons_thing(understander: Understander) -> None:
    frames = understander.understand("one coke for me and two for mary").frames
    assert [(f.goal, _count(f)) for f in frames] == [(SPEAKER, 1), ("mary", 2)]


def test_belongs_to_says_whose_it_is(understander: Understander) -> None:
    frames = understander.understand(
        "The red book belongs to Alex actually. Bring it to him.").frames
    assert [(f.object, f.goal) for f in frames] == [("book", "alex")]


def test_where_a_thing_belongs_then_take_it_there(understander: Understander) -> None:
    frames = understander.understand(
        "the blue book belongs in the living room, take it there").frames
    assert [(f.object, f.goal) for f in frames] == [("book", "living_room")]


def test_a_request_after_an_apology_is_no_question_to_the_robot(
    understander: Understander,
) -> None:
    frames = understander.understand(
        "Sorry to be a pain, but could I trouble you for a glass of water?").frames
    assert [(f.object, f.goal) for f in frames] == [("water", SPEAKER)]


@pytest.mark.parametrize(("text", "thing"), [
    ("after lunch take the bowls to the kitchen", "bowl"),
    ("if you're passing the kitchen grab me an apple", "apple"),
    ("when you get a minute could you put the remote on the sofa", "remote"),
    ("pls bring da remote 2 me", "remote"),
    ("chuck me an apple", "apple"),
    ("the baby's crying, grab me a bottle", "bottle"),
])
def test_words_around_the_task_leave_it_as_it_is(
    understander: Understander, text: str, thing: str
) -> None:
    assert [f.object for f in understander.understand(text).frames] == [thing]


@pytest.mark.parametrize("text", ["anything but a coke please", "bring me a drink that isn't beer"])
def test_a_kind_not_wanted_leaves_the_kind_above(understander: Understander, text: str) -> None:
    assert [f.object for f in understander.understand(text).frames] == ["drink"]


def test_a_thing_asked_for_with_please_is_brought(understander: Understander) -> None:
    frames = understander.understand("a drink please").frames
    assert [(f.object, f.goal) for f in frames] == [("drink", SPEAKER)]


def test_a_bare_count_after_a_comment_counts_its_thing(understander: Understander) -> None:
    frames = understander.understand("we're out of cups on the dining table, put two there").frames
    assert [(f.object, _count(f), f.goal) for f in frames] == [("cup", 2, "dining_table")]


@pytest.mark.parametrize("text", ["are you able to bring me a coke?",
                                  "any chance you could bring me a coke?",
                                  "do you think you could bring me a coke?"])
def test_a_request_asked_as_whether_the_robot_can(understander: Understander, text: str) -> None:
    assert [(f.object, f.goal) for f in understander.understand(text).frames] == [
        ("coke", SPEAKER)]
