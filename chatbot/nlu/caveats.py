"""Qualities said of a thing that the robot cannot judge ("the heaviest cup").

Colour and size become constraints on the thing; an adjective the robot has no sense
for ("heaviest", "coldest", "ripe") cannot, so the robot says it will take any one
rather than pretend it chose by it.
"""

from __future__ import annotations

from chatbot.nlu.parse import Parse
from chatbot.nlu.slots import SlotMentions
from kb.lexicon import Lexicon, colour_of, size_of

JUDGED = frozenset({
    # said of every thing, and no quality to judge: "the other cup", "any same one"
    "other", "same", "next", "last", "first", "second", "third", "only", "whole", "own",
    "certain", "new", "available", "nearest", "closest", "remaining", "different",
})


def unjudged_qualities(parse: Parse, mentions: tuple[SlotMentions, ...],
                       lexicon: Lexicon) -> tuple[str, ...]:
    """Return the adjectives of the frames' objects that are no colour or size we know."""
    found: list[str] = []
    for slots in mentions:
        mention = slots.object
        if mention is None or not 0 <= mention.sentence < len(parse.sentences):
            continue
        sentence = parse.sentences[mention.sentence]
        for child in sentence.children(mention.head):
            text = child.text.lower()
            if child.deprel != "amod" or child.upos != "ADJ" or text in JUDGED:
                continue
            if colour_of(text) or size_of(text) or lexicon.sense(text) is not None:
                continue
            if text not in found:
                found.append(text)
    return tuple(found)


def caveat_text(qualities: tuple[str, ...]) -> str:
    """Return what the robot says about qualities it cannot judge (none: "")."""
    if not qualities:
        return ""
    words = " or ".join(f"'{q}'" for q in qualities)
    return f"I can't tell what is {words}, so I'll take any that fits the rest."
