"""An answer to "Which book: the blue book or Mary's book?" may name what told them apart."""

from __future__ import annotations

from nlu_helpers import lexicon

from chatbot.nlu.checks import pick

CHOICES = ("book1", "book2", "marys_book")
SAID = ("the blue book", "the red book", "Mary's book")


def test_a_colour_picks_the_thing_of_that_colour() -> None:
    assert pick("the red one", CHOICES, lexicon(), None, SAID) == "book2"


def test_an_owner_picks_their_thing() -> None:
    assert pick("Mary's", CHOICES, lexicon(), None, SAID) == "marys_book"


def test_a_word_all_descriptions_share_picks_nothing() -> None:
    assert pick("the book", CHOICES, lexicon(), None, SAID) is None
