"""Order words mark the frame said after the others (real pipeline, shipped models)."""

from __future__ import annotations

from nlu_helpers import read

from chatbot.nlu.understand import Understander


def _thens(understander: Understander, text: str) -> list[bool]:
    result = read(understander, text)
    assert result.ok, result.to_json()
    return [frame.then for frame in result.frames]


def test_then_between_clauses_orders_the_later_one(understander: Understander) -> None:
    assert _thens(understander, "give mary a coke then bring me a pepsi") == [False, True]


def test_then_between_two_objects_of_one_verb(understander: Understander) -> None:
    assert _thens(understander, "bring me the water and then the apple") == [False, True]


def test_a_new_sentence_that_opens_with_then(understander: Understander) -> None:
    assert _thens(understander, "First give Alex the remote. Then bring me a beer.") == [
        False, True,
    ]


def test_after_that_orders_like_then(understander: Understander) -> None:
    got = _thens(understander, "Bring me an apple, and after that give Mary a coke.")
    assert got == [False, True]


def test_and_alone_says_no_order(understander: Understander) -> None:
    assert _thens(understander, "give me the coke and the pepsi") == [False, False]


def test_next_as_an_adjective_says_no_order(understander: Understander) -> None:
    result = read(understander, "put the cup on the desk and bring me the next apple")
    assert not any(frame.then for frame in result.frames)


def test_a_tag_question_is_no_thing_to_fetch(understander: Understander) -> None:
    result = read(understander, "Fetch me the remote, would you?")
    assert result.ok and [f.object for f in result.frames] == ["remote"]
