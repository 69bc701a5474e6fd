"""A fragment before a command that adds to the task names what the command refers to,
and leaves the task as it was ("and the book I meant is the blue one, bring it too")."""

from __future__ import annotations

from asp.planner import Planner
from chatbot.dialogue import Dialogue, ReplyKind
from chatbot.nlu.pipeline import load_parser
from kb.store import KnowledgeBase
from kb.world import load_world


def test_the_fragment_names_it_and_the_task_keeps_its_coke() -> None:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        dialogue = Dialogue(kb, load_parser(), Planner(time_limit_s=20))
        dialogue.handle("Bring me a coke.")
        reply = dialogue.handle("oh and the book I meant is the blue one, bring it too")
    assert reply.kind is ReplyKind.PLAN, reply.text
    assert [f.object for f in reply.frames] == ["coke", "book"]
    assert "blue book" in reply.text
