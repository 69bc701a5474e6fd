"""Natural language understanding: UD parses -> action frames, pronouns, questions.

``frames_for_text`` is the one-shot entry point other commands use (``semplan plan
"..."``); a conversation uses chatbot.nlu.understand.Understander with a Discourse,
or chatbot.dialogue.Dialogue on top of it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

# (kb's modules are imported where used: the parser's own process imports this package
# on its way to chatbot.nlu.pipeline and needs none of them, 40-80 ms of its start)
if TYPE_CHECKING:
    from chatbot.nlu.understand import Understanding
    from kb.frames import Command, Frame
    from kb.lexicon import Lexicon


class LexiconError(ValueError):
    """The world file could not be read into a lexicon; the message is for a person."""


def lexicon_for_world(world: str | None = None) -> Lexicon:
    """Return the lexicon of what the robot knows at the start of ``world`` (default house)."""
    import sqlite3

    from kb.lexicon import Lexicon
    from kb.store import KnowledgeBase, KnowledgeBaseError
    from kb.world import WorldError, load_world

    try:
        with KnowledgeBase.from_world(load_world(world)) as kb:
            return Lexicon.from_snapshot(kb.snapshot())
    except (WorldError, KnowledgeBaseError, sqlite3.Error, OSError) as error:
        raise LexiconError(str(error)) from None


def frames_for_text(text: str, world: str | None = None) -> Command:
    """Return the frames of one command (and the strangers it names); FrameError
    carries the question or the error.

    Reads with the shipped parser (loaded once a process) and the lexicon of ``world``
    (default house, read on each call).
    """
    from chatbot.nlu.pipeline import shipped_parser
    from chatbot.nlu.understand import Understander
    from kb.frames import Command, FrameError

    try:
        lexicon = lexicon_for_world(world)
        parser = shipped_parser()
    except (LexiconError, FileNotFoundError) as error:
        raise FrameError(str(error)) from None
    understanding = Understander(parser, lexicon).understand(text)
    return Command(
        one_shot_frames(understanding), understanding.strangers, understanding.new_kinds
    )


def one_shot_frames(result: Understanding) -> tuple[Frame, ...]:
    """Return the frames of a command said once, with no one to answer a question.

    FrameError carries the question, the error, or the words that were not understood:
    a one-shot command (``semplan plan``, ``semplan run``) does all of what was said or
    nothing, never a part of it without a word.
    """
    from kb.frames import FrameError

    if result.error is not None:
        raise FrameError(result.error)
    if result.clarify is not None:
        raise FrameError(result.clarify.question)
    if result.unread:
        from chatbot.nlu.wording import unread_text

        raise FrameError(
            f"{unread_text(result.unread)} I did nothing: please say the command without it."
        )
    return result.frames
