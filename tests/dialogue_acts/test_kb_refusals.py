"""What the KB refuses to store is said, and the conversation goes on."""

from __future__ import annotations

from chatbot.dialogue_acts.turns import TurnActs
from chatbot.nlu.reply import Reply, ReplyKind
from kb.errors import KnowledgeBaseError


class _Refusing(TurnActs):
    """A turn handler whose act always hits a fact the KB will not store."""

    def __init__(self) -> None:
        self.pending, self.last_frames, self.sought, self.stopped = None, (), (), ()
        self.stop_asked = False

    def _act(self, cleaned: str, *, correcting: bool = False) -> Reply:
        raise KnowledgeBaseError("inRoom(alex,room) names 'room', which the robot does not know")

    def lexicon(self):  # type: ignore[no-untyped-def]
        raise AssertionError("not needed")

    def check_and_plan(self, frames):  # type: ignore[no-untyped-def]
        raise AssertionError("not needed")


def test_a_kb_refusal_is_a_reply_not_a_crash() -> None:
    reply = _Refusing().handle("he is in the garage")
    assert reply.kind is ReplyKind.CANNOT and "Nothing was changed" in reply.text
