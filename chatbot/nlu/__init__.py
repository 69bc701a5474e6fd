"""Natural language understanding: UD parses -> action frames, pronouns, questions.

``frames_for_text`` is the one-shot entry point other commands use (``semplan plan
"..."``); a conversation uses chatbot.nlu.understand.Understander with a Discourse.
"""

from __future__ import annotations

from kb.frames import Frame


def frames_for_text(text: str, world: str | None = None) -> tuple[Frame, ...]:
    """Return the frames of one command; FrameError carries the question or the error.

    Loads the shipped parser and the lexicon of ``world`` (default house) on each call.
    """
    from chatbot.commands.parse import ParseCommandError, load_lexicon
    from chatbot.nlu.pipeline import load_parser
    from chatbot.nlu.understand import Understander
    from kb.frames import FrameError

    try:
        lexicon = load_lexicon(world)
        parser = load_parser()
    except (ParseCommandError, FileNotFoundError) as error:
        raise FrameError(str(error)) from None
    result = Understander(parser, lexicon).understand(text)
    if result.error is not None:
        raise FrameError(result.error)
    if result.clarify is not None:
        raise FrameError(result.clarify.question)
    return result.frames
