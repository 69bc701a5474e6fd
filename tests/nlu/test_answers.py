"""Short replies: yes/no/cancel, statements of where things are, phrases in answers."""

from __future__ import annotations

from nlu_helpers import lexicon

from chatbot.nlu.answers import Gist, gist, is_correction, known_phrases


def test_yes_words_are_yes() -> None:
    assert [gist(t) for t in ("yes", "Sure!", "ok", "go ahead")] == [Gist.YES] * 4


def test_never_mind_and_stop_cancel() -> None:
    assert [gist(t) for t in ("never mind", "Stop.", "forget it")] == [Gist.CANCEL] * 3


def test_i_dont_know_is_recognised() -> None:
    assert gist("I don't know") is Gist.DONT_KNOW


def test_a_correction_starts_with_no_and_says_more() -> None:
    assert is_correction("no, the other cup") and not is_correction("no")


def test_phrases_in_an_answer_keep_their_adjectives() -> None:
    (phrase,) = known_phrases("the big red cup", lexicon())
    assert (phrase.sense.name, phrase.colour, phrase.size) == ("cup", "red", "big")


def test_a_colour_that_is_a_kind_names_the_kind_after_an_article() -> None:
    found = [(p.sense.name, p.colour) for p in known_phrases("an orange", lexicon())]
    assert found == [("orange", None)]


def test_a_colour_before_a_thing_still_describes_it() -> None:
    found = [(p.sense.name, p.colour) for p in known_phrases("the orange cup", lexicon())]
    assert found == [("cup", "orange")]
