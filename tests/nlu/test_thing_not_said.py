"""A delivery whose thing is not said ("bring Alex something", "give James one") asks
what to bring; the person is the recipient, never the thing carried."""

from __future__ import annotations

import pytest
from nlu_helpers import read

from chatbot.nlu.coref import Discourse
from chatbot.nlu.understand import Understander
from chatbot.nlu.wording import ClarifyKind


@pytest.mark.parametrize(
    ("text", "recipient", "source", "question"),
    [
        ("Bring Alex something.", "alex", None, "What should I bring Alex?"),
        ("Get Mary something.", "mary", None, "What should I bring Mary?"),
        ("Get me something from the kitchen.", "speaker", "kitchen", "What should I bring you?"),
        ("Give James one.", "james", None, "What should I give James?"),
    ],
)
def test_the_robot_asks_what_to_bring_the_person(
    understander: Understander, text: str, recipient: str, source: str | None, question: str
) -> None:
    understanding = read(understander, text)
    assert understanding.error is None and understanding.unread == ()
    assert understanding.clarify is not None and understanding.clarify.kind is ClarifyKind.WHAT
    assert understanding.clarify.question == question
    [frame] = understanding.frames
    assert (frame.object, frame.source, frame.goal) == (None, source, recipient)


def test_one_takes_the_kind_said_before(understander: Understander) -> None:
    discourse = Discourse()
    understander.understand("Bring me an apple.", discourse)
    [frame] = understander.understand("Give James one.", discourse).frames
    assert (frame.object, frame.goal) == ("apple", "james")


def test_one_before_a_noun_is_a_count(understander: Understander) -> None:
    [frame] = read(understander, "Give James one apple.").frames
    assert (frame.object, frame.goal) == ("apple", "james")


def test_something_for_a_person_asks_what(understander: Understander) -> None:
    understanding = read(understander, "fetch something for Alex")
    assert understanding.clarify is not None
    assert understanding.clarify.question == "What should I bring Alex?"


def test_a_thing_with_no_kind_is_asked_about(understander: Understander) -> None:
    understanding = understander.understand("bring me a thing")
    assert understanding.clarify is not None and understanding.clarify.slot == "object"
    assert not understanding.unread
