"""Small talk gets a friendly acknowledgement; a line that asks for anything is no small talk."""

from __future__ import annotations

import pytest

from chatbot.dialogue_acts.small_talk import Chat, small_talk


@pytest.mark.parametrize("text", ["thanks", "thx!!", "ty", "thank you so much", "cheers mate",
                                  "thank you, robot", "thanks buddy"])
def test_thanks_is_thanks(text: str) -> None:
    assert small_talk(text) is Chat.THANKS


@pytest.mark.parametrize("text", ["good morning", "Hello!", "hey", "how's it going"])
def test_a_greeting_is_a_greeting(text: str) -> None:
    assert small_talk(text) is Chat.GREETING


@pytest.mark.parametrize("text", ["great", "cool", "good robot", "yes like that", "well done"])
def test_praise_is_praise(text: str) -> None:
    assert small_talk(text) is Chat.PRAISE


@pytest.mark.parametrize("text", ["thanks, bring me a coke", "I'm bored", "the red one", "ok", ""])
def test_a_line_that_asks_or_tells_is_no_small_talk(text: str) -> None:
    assert small_talk(text) is None
