"""A handing verb said once for two deliveries is said again before the second."""

from __future__ import annotations

import pytest

from chatbot.nlu.gapping import with_step_verbs_said_again, with_verbs_said_again


@pytest.mark.parametrize(("said", "in_full"), [
    ("Give her the green apple and him a towel.",
     "Give her the green apple and give him a towel."),
    ("bring Alex a coke and me a beer", "bring Alex a coke and bring me a beer"),
])
def test_the_verb_is_said_again_for_the_second_recipient(said: str, in_full: str) -> None:
    assert with_verbs_said_again(said) == in_full


@pytest.mark.parametrize("said", ["give me a cup and then a bowl",
                                  "give the cup to Mary and the bowl to James"])
def test_lines_with_no_second_recipient_stay(said: str) -> None:
    assert with_verbs_said_again(said) == said


@pytest.mark.parametrize(("said", "in_full"), [
    ("first find James, then Alex", "first find James, then find Alex"),
    ("find the remote and then the charger", "find the remote, then find the charger"),
])
def test_a_step_verb_is_said_again_after_then(said: str, in_full: str) -> None:
    assert with_step_verbs_said_again(said) == in_full


def test_a_step_with_a_verb_of_its_own_stays() -> None:
    said = "find the cup, then bring it to me"
    assert with_step_verbs_said_again(said) == said
