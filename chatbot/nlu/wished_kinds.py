"""Kinds of things a wish names that the robot has no word for, taken up by the command:
"I need a pen, bring one over".

A kind unknown in the object slot of a command is learnt as a new kind (new_kinds.py);
in a wish beside the command it was left unknown, so the command's "one" stood for
nothing and the robot asked what to bring. The wish's plain unknown noun is the same
kind of thing to look for.
"""

from __future__ import annotations

import re

from chatbot.nlu.frames import Reading
from chatbot.nlu.mentions import MentionKind
from chatbot.nlu.parse import Parse
from chatbot.nlu.spelling import nearest_word
from chatbot.nlu.wordtests import is_attribute_text
from kb.lexicon import Lexicon, singulars_of
from kb.lexicon_words import NOT_THINGS

_KIND_WORD = re.compile(r"[a-z]{3,24}")


def wished_kinds(reading: Reading, parse: Parse, lexicon: Lexicon) -> tuple[str, ...]:
    """Return the unknown kinds the reading's wishes name ("a pen"), none a slip of a
    known word."""
    kinds: list[str] = []
    for slots in reading.wished:
        mention = slots.object
        if mention is None or mention.kind is not MentionKind.UNKNOWN:
            continue
        if not 0 <= mention.sentence < len(parse.sentences):
            continue
        word = parse.sentences[mention.sentence].word(mention.head)
        typed = word.text.lower()
        if word.upos != "NOUN" or any(
            w != typed and not is_attribute_text(w) for w in mention.text.lower().split()
        ):
            continue  # one plain noun, with a number, colour or size at most
        lemma = (word.lemma or word.text).lower()
        kind = lemma if lemma in singulars_of(typed) else typed
        if kind in NOT_THINGS:
            continue  # "I need a break": nothing to carry
        if _KIND_WORD.fullmatch(kind) and lexicon.sense(kind) is None and (
            nearest_word(kind, lexicon) is None
        ):
            kinds.append(kind)
    return tuple(dict.fromkeys(kinds))
