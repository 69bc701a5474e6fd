"""Lead-ins ("stop, ...", "no wait, ...") come off a line; "instead" comes off a command."""

from __future__ import annotations

import pytest

from chatbot.dialogue_acts.interruptions import (
    interruption_of,
    is_resume,
    small_talk_first,
    stays_put,
    without_instead,
)
from chatbot.dialogue_acts.small_talk import Chat


def test_stop_before_a_command_stops_and_keeps_the_command() -> None:
    found = interruption_of("Stop, bring me a beer instead")
    assert found is not None and found.stops and found.rest == "bring me a beer instead"


def test_stop_alone_is_no_lead_in() -> None:
    assert interruption_of("stop") is None


def test_stop_needs_a_mark_to_be_a_lead_in() -> None:
    assert interruption_of("stop bringing the coke") is None


def test_wait_before_a_cancel_leaves_the_cancel() -> None:
    found = interruption_of("wait, cancel that")
    assert found is not None and not found.stops and found.rest == "cancel that"


def test_no_wait_says_the_rest_corrects() -> None:
    found = interruption_of("no wait, only two")
    assert found is not None and found.correcting and found.rest == "only two"


def test_lead_ins_come_off_one_after_another() -> None:
    found = interruption_of("hold on, sorry, go to the bedroom")
    assert found is not None and found.correcting and found.rest == "go to the bedroom"


def test_a_preamble_before_a_colon_comes_off_after_a_stop() -> None:
    found = interruption_of("Drop that, something more important: bring Mary her book")
    assert found is not None and found.stops and found.rest == "bring Mary her book"


def test_small_talk_before_a_command_is_taken_off() -> None:
    assert small_talk_first("haha just kidding. bring me an apple") == (
        Chat.LAUGH, "bring me an apple"
    )


def test_instead_and_what_it_replaces_come_off() -> None:
    assert without_instead("bring me an orange instead") == "bring me an orange"
    assert without_instead("bring me a beer instead of the coke, please") == (
        "bring me a beer, please"
    )


def test_carry_on_resumes() -> None:
    assert is_resume("ok carry on") and not is_resume("carry the cup")


def test_wait_with_no_mark_after_it_is_a_command() -> None:
    assert interruption_of("wait for me in the kitchen") is None
    assert interruption_of("hold on to the cup") is None


@pytest.mark.parametrize("said", ["just stay here", "stay put", "ok, don't move", "stay"])
def test_staying_put_after_a_stop_asks_for_nothing_more(said: str) -> None:
    assert stays_put(said)


@pytest.mark.parametrize("said", ["stay in the kitchen", "go to the kitchen and stay there"])
def test_staying_somewhere_else_is_a_move(said: str) -> None:
    assert not stays_put(said)


@pytest.mark.parametrize("text", ["sorry, false alarm, carry on", "my bad, you can continue",
                                  "oh never mind, go on"])
def test_carry_on_after_an_apology_resumes(text: str) -> None:
    assert is_resume(text)


def test_an_apology_alone_does_not_resume() -> None:
    assert not is_resume("sorry, false alarm")
