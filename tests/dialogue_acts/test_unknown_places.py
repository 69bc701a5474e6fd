"""A fact about a kind of place the house has none of is answered plainly (issue 11):
the robot says it knows no such place; nothing asked of it failed."""

from __future__ import annotations

from chatbot.dialogue import Dialogue, ReplyKind


def test_a_thing_in_a_kind_of_place_the_house_lacks_is_answered(dialogue: Dialogue) -> None:
    reply = dialogue.handle("the bowl's in the sink")
    assert reply.kind is ReplyKind.ACK and "sink" in reply.text, reply.text


def test_a_place_that_fits_several_is_not_taken(dialogue: Dialogue) -> None:
    assert dialogue.handle("the cup is on the table").kind is ReplyKind.CANNOT
