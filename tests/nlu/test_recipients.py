"""Several people in one command: each gets a thing, or the thing said for them."""

from __future__ import annotations

import pytest

from chatbot.nlu.understand import Understander


def deliveries(understander: Understander, text: str) -> list[tuple[str | None, str | None]]:
    understanding = understander.understand(text)
    assert understanding.error is None, understanding.error
    return [(f.object, f.goal) for f in understanding.frames]


@pytest.mark.parametrize(
    "text",
    ["give a coke to Mary and a beer to James", "give Mary a coke and James a beer"],
)
def test_each_person_gets_the_thing_said_for_them(understander: Understander, text: str) -> None:
    assert deliveries(understander, text) == [("coke", "mary"), ("beer", "james")]


@pytest.mark.parametrize(
    "text",
    ["give a coke to Mary and to James", "bring Mary and James a coke",
     "bring a coke to Mary and James"],
)
def test_one_thing_said_for_several_people_is_one_each(
    understander: Understander, text: str
) -> None:
    assert [goal for _, goal in deliveries(understander, text)] == ["mary", "james"]
    assert {thing for thing, _ in deliveries(understander, text)} == {"coke"}


def test_a_name_after_a_comma_is_still_a_vocative(understander: Understander) -> None:
    assert deliveries(understander, "bring me a coke, James") == [("coke", "speaker")]


def test_a_person_after_a_thing_is_no_second_recipient(understander: Understander) -> None:
    understanding = understander.understand("give a cup and Mary to James")
    assert understanding.error is not None and "Mary" in understanding.error
