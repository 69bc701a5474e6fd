"""Small talk gets a friendly acknowledgement; a line that asks for anything is no small talk."""

from __future__ import annotations

import pytest

from chatbot.dialogue_acts.small_talk import Chat, person_remarked_on, small_talk
from kb.lexicon import Lexicon
from kb.store import KnowledgeBase
from kb.world import load_world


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


@pytest.fixture(scope="module")
def lexicon() -> Lexicon:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        return Lexicon.from_snapshot(kb.snapshot())


@pytest.mark.parametrize(("text", "person"), [
    ("James looks hungry", "james"), ("Mary is so tired", "mary"), ("Alex's thirsty", "alex"),
])
def test_a_remark_on_how_a_person_is_names_the_person(
    text: str, person: str, lexicon: Lexicon
) -> None:
    assert person_remarked_on(text, lexicon) == person


@pytest.mark.parametrize("text", ["Mary is in the kitchen", "the cup looks hungry", "Mary"])
def test_a_statement_or_a_thing_is_no_remark_on_a_person(text: str, lexicon: Lexicon) -> None:
    assert person_remarked_on(text, lexicon) is None
