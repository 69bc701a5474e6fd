"""One fact said, the statement it is part of, and the words of a clause.

The data chatbot.nlu.statements reads clauses into, and the scratch memory of what a
statement has named so far (so "she" in "Lisa is my sister, she's in the guest room"
is Lisa before the dialogue knows her).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

from chatbot.nlu.answers import Phrase
from chatbot.nlu.coref import Discourse
from chatbot.nlu.mentions import Mention, MentionKind
from kb.lexicon import Sense

_TOKEN = re.compile(r"[A-Za-z0-9]+(?:'[A-Za-z]+)?")


@dataclass(frozen=True)
class Told:
    """One fact said: a thing or person, perhaps where it is, perhaps whose it is.

    ``thing`` names a known person or a kind of thing; ``new_name`` is a person the
    robot does not know yet ("Lisa"), with ``gender`` where the words say it.
    """

    thing: Phrase | None
    new_name: str | None = None
    gender: str | None = None
    preposition: str | None = None
    place: Sense | None = None
    room: Sense | None = None
    """The room said with a piece of furniture named by its kind ("the bed in the bedroom")."""
    owner: str | None = None
    """A person id, or SPEAKER for "my"."""
    words: str = ""
    """The clause as said, to name it back when it cannot be used."""
    pronoun: bool = False
    """Said as "it" / "they": perhaps the thing of an earlier fact of the same statement."""
    same_as: int | None = None
    """The index of the earlier fact of the statement about the same thing."""
    unknown: str | None = None
    """A noun the robot does not know ("my phone is on the bed": "phone")."""


@dataclass(frozen=True)
class Statement:
    """The facts an utterance states, in order, and the command said with them."""

    facts: tuple[Told, ...]
    rest: str = ""
    new_kinds: tuple[str, ...] = ()
    """Kinds of things it names that the robot had no word for ("my phone is on the
    bed"): learnt with the facts (the open world, as for a command)."""


@dataclass(frozen=True)
class Word:
    text: str
    lower: str
    capital: bool


def clause_words(clause: str) -> list[Word]:
    out: list[Word] = []
    for token in _TOKEN.findall(clause.replace("\u2019", "'")):
        lower = token.lower()
        # "it's", "she's", "Tom's in ..." -> the word and "is"; a possessive stays whole
        if lower.endswith(("'s", "'re", "'m")) and lower not in ("let's",):
            stem, suffix = lower.split("'", 1)
            out.append(Word(token[: len(stem)], stem, token[:1].isupper()))
            out.append(Word("'" + suffix, "'" + suffix, False))
            continue
        out.append(Word(token, lower, token[:1].isupper()))
    return out


def with_place(
    told: Told, prep: str, place: Sense, room: Sense | None, said: str
) -> Told:
    return replace(told, preposition=prep, place=place, room=room, words=said)


def name_mention(name: str, gender: str | None) -> Mention:
    return Mention(MentionKind.UNKNOWN_NAME, name, 0, 0, name.lower(), "human", False, gender)


def remember_told(scratch: Discourse, told: Told) -> None:
    if told.new_name is not None:
        scratch.remember(name_mention(told.new_name, told.gender))
    elif told.thing is not None:
        sense = told.thing.sense
        kind = MentionKind.ENTITY if sense.is_entity else MentionKind.TYPE
        gender = told.gender
        scratch.remember(
            Mention(kind, sense.name, 0, 0, sense.name, sense.top, sense.plural, gender,
                    told.thing.number, told.thing.colour, told.thing.size)
        )
