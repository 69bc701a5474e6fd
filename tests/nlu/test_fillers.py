"""Words around a request that ask nothing are taken out before parsing."""

from __future__ import annotations

import pytest

from chatbot.nlu.fillers import without_fillers


@pytest.mark.parametrize(
    ("typed", "plain"),
    [
        ("Um, so, could you bring me an apple?", "Could you bring me an apple?"),
        ("erm can you get me a beer", "can you get me a beer"),
        ("Thank you in advance - bring me a pepsi", "Bring me a pepsi"),
        ("hey robot, grab me the remote", "grab me the remote"),
        ("right, well, take a cup to Alex", "take a cup to Alex"),
        ("hmm let me think... bring me a water", "bring me a water"),
    ],
)
def test_openers_and_hesitations_go(typed: str, plain: str) -> None:
    assert without_fillers(typed) == plain


def test_an_afterthought_at_the_end_goes() -> None:
    assert without_fillers("bring Mary a coke I guess") == "bring Mary a coke"


def test_like_between_commas_goes() -> None:
    assert without_fillers("grab, like, the remote") == "grab, the remote"


@pytest.mark.parametrize(
    "typed",
    ["look for the keys", "put it on the shelf as well", "bring me the right one",
     "like the red one", "now"],
)
def test_words_of_the_task_stay(typed: str) -> None:
    assert without_fillers(typed) == typed


def test_a_turn_of_nothing_but_fillers_is_kept_whole() -> None:
    assert without_fillers("ok, thanks in advance") == "ok, thanks in advance"


def test_a_later_sentence_loses_its_opener_too() -> None:
    assert without_fillers("Thanks. Um, bring me a coke") == "Thanks. bring me a coke"


def test_thanks_closing_a_request_goes() -> None:
    said = "I'd love a bowl brought over, cheers."
    assert without_fillers(said) == "I'd love a bowl brought over."


def test_haste_closing_a_request_goes() -> None:
    assert without_fillers("fetch me a beer from the fridge real quick") == (
        "fetch me a beer from the fridge")
