"""A wish is a request: the speaker's, or another person's for them; a wish a command
takes up with "one" or "it" names the thing and adds no task of its own."""

from __future__ import annotations

import pytest

from chatbot.nlu.understand import Understander
from kb.frames import SPEAKER, Action


@pytest.mark.parametrize(
    ("said", "person", "thing"),
    [("Mary wants a coke", "mary", "coke"), ("James needs a cup", "james", "cup"),
     ("Alex would like a beer", "alex", "beer"), ("James could use an apple", "james", "apple"),
     ("Mary fancies a beer", "mary", "beer")],
)
def test_a_persons_wish_is_a_delivery_to_them(
    understander: Understander, said: str, person: str, thing: str
) -> None:
    [frame] = understander.understand(said).frames
    assert (frame.action, frame.object, frame.goal) == (Action.BRING, thing, person)


def test_a_taste_is_no_wish(understander: Understander) -> None:
    assert not understander.understand("Mary likes apples").frames


def test_she_wishing_is_the_woman_said_before(understander: Understander) -> None:
    frames = understander.understand("Give Mary a cup. She also wants an apple.").frames
    assert [(f.object, f.goal) for f in frames] == [("cup", "mary"), ("apple", "mary")]


@pytest.mark.parametrize(
    "said",
    ["I want an apple, bring me one", "I want an apple. Can you bring me one?",
     "I need an apple, get me one please"],
)
def test_a_wish_taken_up_by_one_is_one_delivery(understander: Understander, said: str) -> None:
    understanding = understander.understand(said)
    [frame] = understanding.frames
    assert (frame.action, frame.object, frame.goal) == (Action.BRING, "apple", SPEAKER)
    assert not understanding.unread


@pytest.mark.parametrize(
    ("said", "person", "thing"),
    [("James is asking for some water", "james", "water"),
     ("Mary should get a coke", "mary", "coke"),
     ("It would be nice to have the remote over here", SPEAKER, "remote"),
     ("I'd like an orange brought over here", SPEAKER, "orange"),
     ("Alex is thirsty", "alex", "drink")],
)
def test_wishes_in_other_words_are_deliveries(
    understander: Understander, said: str, person: str, thing: str
) -> None:
    [frame] = understander.understand(said).frames
    assert (frame.object, frame.goal) == (thing, person)


def test_a_person_named_in_a_clause_that_is_no_command_is_an_antecedent(
    understander: Understander,
) -> None:
    said = "Mary has been asking all morning, so would you take her three oranges"
    [frame] = understander.understand(said).frames
    assert (frame.object, frame.goal) == ("orange", "mary")


def test_some_alone_is_some_of_the_kind_said_before(understander: Understander) -> None:
    frames = understander.understand("Bring Mary some water, then bring me some too").frames
    assert [(f.object, f.goal) for f in frames] == [("water", "mary"), ("water", SPEAKER)]
