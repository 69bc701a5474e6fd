"""A request said as a remark or a fact is the request it is, in the chat as in `plan`."""

from __future__ import annotations

import pytest

from chatbot.dialogue import Dialogue
from kb.frames import Action


@pytest.mark.parametrize(("line", "thing", "goal"), [
    ("James is looking for his phone", "phone", "james"),
    ("it would be nice to have the remote here", "remote", "speaker"),
    ("someone should take the pepsi to James", "pepsi", "james"),
    ("Alex says he wants a coke", "coke", "alex"),
    ("Mary's thirsty", "drink", "mary"),
])
def test_a_wish_said_as_a_remark_is_a_delivery(
    dialogue: Dialogue, line: str, thing: str, goal: str
) -> None:
    reply = dialogue.handle(line)
    assert [(f.object, f.goal) for f in reply.frames] == [(thing, goal)]


@pytest.mark.parametrize("line", ["the remote belongs on the sofa",
                                  "my cup should go back to the cupboard"])
def test_where_a_thing_belongs_is_a_put(dialogue: Dialogue, line: str) -> None:
    reply = dialogue.handle(line)
    assert [f.action for f in reply.frames] == [Action.PUT]


def test_where_a_thing_is_stays_a_fact(dialogue: Dialogue) -> None:
    reply = dialogue.handle("the remote is on the sofa")
    assert reply.kind.value == "ack" and not reply.frames
