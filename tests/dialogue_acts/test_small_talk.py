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


@pytest.mark.parametrize("text", ["ugh, I'm so tired", "I'm bored", "wow, it's hot today"])
def test_how_one_feels_is_a_feeling(text: str) -> None:
    assert small_talk(text) is Chat.FEELING


@pytest.mark.parametrize("text", ["I'm hungry", "I'm thirsty", "an orange is fine"])
def test_a_need_or_an_answer_is_no_feeling(text: str) -> None:
    assert small_talk(text) is None


@pytest.mark.parametrize("text", ["thanks, bring me a coke", "the red one", "ok", ""])
def test_a_line_that_asks_or_tells_is_no_small_talk(text: str) -> None:
    assert small_talk(text) is None
