"""Other names of our things and furniture: clicker, shelf, water bottle, a compound
whose first word is unknown but whose head is a kind we know."""

from __future__ import annotations

import pytest

from chatbot.nlu.understand import Understander
from kb.frames import Action


def test_the_shipped_parser_reads_a_clicker_as_the_remote(understander: Understander) -> None:
    [frame] = understander.understand("bring me the clicker").frames
    assert frame.object == "remote"


def test_the_shelf_of_a_house_with_only_a_bookshelf_is_the_bookshelf(
    understander: Understander,
) -> None:
    [frame] = understander.understand("take the book from the shelf").frames
    assert frame.source == "bookshelf"


@pytest.mark.parametrize("text", ["find a juice bottle", "find the juice box"])
def test_a_container_named_after_its_contents_is_the_contents(
    understander: Understander, text: str
) -> None:
    understanding = understander.understand(text)
    assert understanding.error is None, understanding.error
    [frame] = understanding.frames
    assert (frame.action, frame.object) == (Action.FIND, "juice")


def test_a_compound_with_an_unknown_first_word_is_its_head(understander: Understander) -> None:
    understanding = understander.understand("get me the xbox controller")
    assert understanding.error is None, understanding.error
    [frame] = understanding.frames
    assert frame.object == "remote"


def test_the_shipped_parser_reads_a_part_of_furniture_as_the_furniture(
    understander: Understander,
) -> None:
    understanding = understander.understand("put the pear on the top shelf")
    assert not understanding.unread
    [frame] = understanding.frames
    assert (frame.action, frame.goal) == (Action.PUT, "bookshelf")
