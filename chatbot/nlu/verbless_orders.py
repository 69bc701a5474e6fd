"""Orders said with no verb at all, given the verb they leave out.

People bark orders as a list of pieces: "a bowl, to me, now", "for Mary: one banana",
"three pepsis for me please", "orange on the living room table", "over here, robot!",
or say where a thing belongs: "the red book goes on the bed". With no action verb the
clause rules find nothing (verbless.py reads only wishes, needs and where-questions),
so the text is read once more with the verb the pieces imply:
- a thing with a recipient ("to me", "for Mary") is a delivery: "bring ...";
- a thing with a place on or in something is a put: "put ...";
- "(over) here" alone is "come here".
Only an utterance that was understood as no order at all is read again, so a command
with a verb of its own never gets a second one.
"""

from __future__ import annotations

import re

# Pieces said around a verbless order that change nothing: "now", "please", "thanks".
_AROUND = re.compile(
    r"(?:^|[\s,])(?:now|right\s+now|please|pls|plz|thanks|thank\s+you|cheers|quick(?:ly)?)"
    r"(?=[\s,.!?]*$)", re.IGNORECASE)
_ROBOT_CALLED = re.compile(r"(?:^|,)\s*(?:hey\s+)?robot\s*(?=[,.!?]|$)", re.IGNORECASE)

# "for Mary: one banana", "to James - a cup": the recipient said first, as a heading
_RECIPIENT_FIRST = re.compile(
    r"^\s*((?:for|to)\s+(?:me|us|[A-Za-z]+))\s*[:\-\u2013\u2014,]\s*(.+?)\s*$", re.IGNORECASE)
# "Mary - water", "James: two apples": a name said as a heading, then the thing
_NAME_THEN_THING = re.compile(
    r"^\s*(?P<whom>(?-i:[A-Z][a-z]+)|me)\s*[:\-\u2013\u2014]\s*"
    r"(?P<thing>(?:(?:a|an|some|the|one|two|three|four|\d+)\s+)?[a-z]+(?:\s+[a-z]+)?)\s*$",
    re.IGNORECASE)
# "to me", "for Mary", "to the guest": whom the thing is for
_RECIPIENT = re.compile(r"\b(?:to|for)\s+(?:me|us|him|her|them|[A-Z][a-z]+|the\s+\w+)\b")
# "on the table", "in the fridge", "into the box": where the thing is to be
_PLACEMENT = re.compile(
    r"\b(?:on|onto|in|into|inside|on\s+top\s+of|next\s+to|beside|under)\s+"
    r"(?:the|my|your|his|her|our|their|a|this|that)\b", re.IGNORECASE)
# "the red book goes on the bed", "the cups belong in the cupboard"
_BELONGS = re.compile(
    r"^(?P<thing>.+?)\s+(?:goes|go|belongs|belong|should\s+go|needs\s+to\s+go|has\s+to\s+go)"
    r"\s+(?:back\s+)?(?P<place>(?:on|onto|in|into|inside|under|next\s+to|beside|to)\s+.+)$",
    re.IGNORECASE)
_HERE = re.compile(r"^(?:over\s+|right\s+|come\s+)?here|this\s+way$", re.IGNORECASE)


def with_verb_supplied(text: str) -> str | None:
    """Return the order ``text`` gives with its verb put in ("a bowl, to me" -> "bring
    a bowl to me"), or None if it says no recipient, place or "here" to tell which."""
    plain = " ".join(_ROBOT_CALLED.sub("", text).split())
    sentences = [s for s in re.split(r"(?<=[.!?])\s+", plain) if s.strip(" .!?")]
    fetched = _fetched_here(sentences)
    if fetched is not None:
        return fetched
    orders = [_order_of(_bare(s)) for s in sentences]
    said = [o for o in orders if o]
    if len(said) != 1:
        return None  # nothing to read, or two pieces of two orders: too much to guess
    return said[0]


# "there's a mug on the counter", "the keys are in the drawer": a statement, no order
_SAYING = re.compile(
    r"\b(?:is|are|was|were|am|be|been|there'?s|theres|here'?s|it'?s|(?-i:[A-Za-z]+)'s\s+"
    r"(?:on|in|at|by|under|next))\b", re.IGNORECASE)


# "sorry, the other one on the shelf", "no, it on the table": a correction of what was
# said before, or a thing said before; a verbless order names its thing outright
_REFERS_BACK = re.compile(
    r"^(?:sorry|no|nope|actually|oops|wait|I\s+mean|not|rather|instead)\b|"
    r"\b(?:other|it|them|same|instead)\b|"
    # "the red one on the table" ("one banana" is a number)
    r"\bones?(?=\s*$|\s*[,.!?]|\s+(?:on|in|at|by|from|to|for|into|onto|under|next|please)\b)",
    re.IGNORECASE)


_URGENT = re.compile(r"(?:right\s+)?now|asap|quick(?:ly)?|immediately|pronto|at\s+once",
                     re.IGNORECASE)


_ASKED = re.compile(r"[\s,]*\b(?:please|pls|plz|thanks|thank\s+you|cheers)\s*$", re.IGNORECASE)
_COUNTED_START = re.compile(r"^(?:a|an|some|one|two|three|four|five|\d+|my|the)\s", re.IGNORECASE)


def fetched_now(text: str) -> str | None:
    """Return "bring the water here" for "water. now." and "a drink please": a thing said
    alone, with how soon said apart or asked for, is a thing wanted where the speaker is
    (tried after the reading as a place to go, so "bedroom. now." stays a move)."""
    plain = " ".join(_ROBOT_CALLED.sub("", text).split())
    sentences = [s.strip().rstrip(".!?").strip() for s in re.split(r"(?<=[.!?])\s+", plain)]
    sentences = [s for s in sentences if s]
    urgent = [s for s in sentences if _URGENT.fullmatch(s)]
    things = [s for s in sentences if s not in urgent]
    asked = len(things) == 1 and _ASKED.search(things[0]) is not None
    if not (urgent or asked) or len(things) != 1:
        return None
    thing = _ASKED.sub("", things[0]).strip(" ,")  # "a drink please": a drink, asked for
    if "," in thing or not urgent and not _COUNTED_START.match(thing):
        return None  # ("the kitchen please" is read as a place to go before this)
    if _SAYING.search(thing) or _REFERS_BACK.search(thing) or len(thing.split()) > 4:
        return None
    return f"bring {_lower_first(thing)} here"


def _fetched_here(sentences: list[str]) -> str | None:
    """Return "bring the orange here" for "Orange. Here. Now.": a thing, and "here"
    said apart, is a thing to bring where the speaker is."""
    said = [b for b in map(_bare, sentences) if b]
    if len(said) < 2 or not any(_HERE.fullmatch(b) for b in said):
        return None
    things = [b for b in said if not _HERE.fullmatch(b)]
    if len(things) != 1 or _SAYING.search(things[0]) or _REFERS_BACK.search(things[0]):
        return None
    return f"bring {_lower_first(things[0])} here"


def _bare(sentence: str) -> str:
    """Return a sentence without its end and the words around an order ("now")."""
    return _AROUND.sub("", sentence.strip().rstrip(".!?").strip()).strip(" ,")


def _order_of(bare: str) -> str | None:
    if not bare or _SAYING.search(bare) or _REFERS_BACK.search(bare):
        return None
    if _HERE.fullmatch(bare):
        return "come here"
    belongs = _BELONGS.match(bare)
    if belongs:
        return f"put {belongs['thing']} {belongs['place']}"
    named = _NAME_THEN_THING.match(bare)
    if named:  # "Mary - water": the person, then what is for them
        return f"bring {named['thing']} to {named['whom']}"
    first = _RECIPIENT_FIRST.match(bare)
    if first:
        preposition, _, whom = first[1].partition(" ")
        bare = f"{first[2]} {preposition.lower()} {whom}"
    pieces = " ".join(p.strip() for p in bare.split(",") if p.strip())
    if _RECIPIENT.search(pieces):
        return f"bring {_lower_first(pieces)}"
    if _PLACEMENT.search(pieces):
        return f"put {_lower_first(pieces)}"
    if _A_PLACE.fullmatch(pieces):
        # "bedroom. now.", "the kitchen please": where to go (read again, a thing
        # named so is no order: "go to the apple" is not understood)
        return f"go to {pieces}" if pieces.lower().startswith("the ") else f"go to the {pieces}"
    return None


# a place said alone: one to three words, no article but "the" ("guest bedroom")
_A_PLACE = re.compile(r"(?:the\s+)?[A-Za-z]+(?:\s+[A-Za-z]+){0,2}", re.IGNORECASE)


def _lower_first(words: str) -> str:
    first, _, rest = words.partition(" ")
    # "A bowl" opened the sentence; a name ("Mary") keeps its capital
    lowered = first.lower() if first.lower() in ("a", "an", "the", "one", "some") else first
    return f"{lowered} {rest}".strip()
