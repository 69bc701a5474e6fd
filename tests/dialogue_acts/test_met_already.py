"""A command whose goal holds already, or a correction that changes nothing, is answered
so at once (issue 11): the reply says what holds, not "OK, I will ..." and then, from
the executive, that nothing was to do."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from asp.planner import Planner
from chatbot.dialogue import Dialogue, ReplyKind
from chatbot.nlu.understand import Parser
from kb.facts import Fact, Pred
from kb.store import KnowledgeBase
from kb.world import load_world


@pytest.fixture
def kb() -> Iterator[KnowledgeBase]:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        yield kb


def test_bringing_a_person_the_thing_they_hold_says_they_have_it(
    kb: KnowledgeBase, parser: Parser
) -> None:
    snapshot = kb.snapshot()
    books = {e.id for e in snapshot.entities.values() if e.type == "book"}
    red = next(str(f.args[0]) for f in snapshot.believed_facts()
               if f.pred is Pred.COLOUR and f.args[0] in books and f.args[1] == "red")
    kb.believe(Fact(Pred.IS_HELD, (red, "mary")), kb.now)
    reply = Dialogue(kb, parser, Planner(time_limit_s=20)).handle("Bring Mary the red book.")
    assert reply.kind is ReplyKind.ACK and "already has" in reply.text, reply.text


def test_going_to_the_room_the_robot_is_in_says_it_is_there(
    kb: KnowledgeBase, parser: Parser
) -> None:
    reply = Dialogue(kb, parser, Planner(time_limit_s=20)).handle("Go to the study.")
    assert reply.kind is ReplyKind.ACK and "already in" in reply.text, reply.text


def test_going_to_another_room_is_planned(
    kb: KnowledgeBase, parser: Parser
) -> None:
    reply = Dialogue(kb, parser, Planner(time_limit_s=20)).handle("Go to the kitchen.")
    assert reply.kind is ReplyKind.PLAN, reply.text


def test_a_correction_that_changes_nothing_confirms_the_task(
    kb: KnowledgeBase, parser: Parser
) -> None:
    dialogue = Dialogue(kb, parser, Planner(time_limit_s=20))
    dialogue.handle("Bring Mary an orange and bring Alex an orange.")
    reply = dialogue.handle("yes just one each")
    assert reply.kind is ReplyKind.ACK and len(reply.frames) == 2, reply.text
