"""What the robot says to a line that asks it nothing (chatbot.dialogue_acts.remarks)."""

from __future__ import annotations

from chatbot.dialogue_acts.remarks import Piece, Shape

_SAID = {
    Shape.QUESTION: "I can't answer that, I'm afraid; I can fetch, carry and find things.",
    Shape.STATEMENT: "I see.",
    Shape.CHAT: "OK.",
}


def remark_reply(pieces: tuple[Piece, ...]) -> str:
    """Return the words for a line of remarks: a question is answered first, as asked."""
    for shape in (Shape.QUESTION, Shape.STATEMENT, Shape.CHAT):
        if any(p.shape is shape for p in pieces):
            return _SAID[shape]
    return _SAID[Shape.CHAT]
