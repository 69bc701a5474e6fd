"""A one-shot command read as the chat reads a line, where the command reader gives up.

`semplan plan "<text>"` and `semplan run "<text>"` read a command with the
understander alone (chatbot.nlu.frames_for_text): a request with a remark beside it
("could you grab me a coke, think there's some in the fridge"), a wish said of someone
else ("Mary's thirsty"), a want in other words ("I'd like an apple, if it's not too
much trouble") are read only by the dialogue's acts. A line the understander cannot
plan is read once more by a fresh dialogue on the KB the command plans from, so the
commands and the chat agree on what a line asks; what the line tells (where things
are, who someone is, a kind never heard of) lands in that KB, as in the chat.
"""

from __future__ import annotations

import contextlib
import sys

from asp.planner import Planner
from chatbot.commands.common import CommandError
from chatbot.dialogue import Dialogue, ReplyKind
from chatbot.nlu.wording import unread_text
from kb.frames import Frame
from kb.store import KnowledgeBase


def frames_read_as_chat(text: str, kb: KnowledgeBase, planner: Planner) -> tuple[Frame, ...]:
    """Return the frames the chat would plan for ``text`` said first, on ``kb``; its
    question (status "clarify") or its other reply (status "error") as a CommandError.
    The frames name the KB's ids: strangers it met are people of ``kb`` now."""
    from chatbot.nlu.pipeline import shipped_parser

    with contextlib.redirect_stdout(sys.stderr):  # the parser's prints stay off the JSON
        reply = Dialogue(kb, shipped_parser(), planner).handle(text)
    if reply.kind is ReplyKind.PLAN and not reply.unread:
        return reply.frames
    if reply.kind is ReplyKind.PLAN:  # a one-shot command does all it was told or nothing
        said = unread_text(reply.unread)
        raise CommandError(f"{said} I did nothing: please say the command without it.")
    if reply.kind is ReplyKind.QUESTION:
        raise CommandError(reply.text, status="clarify", candidates=list(reply.choices))
    raise CommandError(reply.text)
