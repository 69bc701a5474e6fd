"""Replies with no verb that edit the last task: "Mary too", "actually three", "not James, Mary".

A fragment is read word by word against the lexicon, as answers are: the people,
things, places, numbers and qualities it names, which of them it takes back ("not
James", "one, not two"), and what it does with the rest: adds a task like the last
("and a beer for me", "Jamie wants one too"), rewrites the last ("make that two", "no,
the red one") or swaps two ("the other way round"). A word it cannot place makes the
line no fragment: it is read as a command or a statement instead.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from enum import StrEnum

from chatbot.dialogue_acts.fragment_phrases import is_furniture, named_with_one, same_place_at
from chatbot.dialogue_acts.fragment_text import fragment_words
from chatbot.dialogue_acts.fragment_words import (
    ANY_QUALITY,
    ANY_WORDS,
    ARTICLES,
    FILLERS,
    KIND_WORDS,
    MARKERS,
    NEGATIONS,
    OF_THEM,
    ONE,
    PEOPLE_PRONOUNS,
    PRAISE,
    PREPOSITIONS,
    QUALITY_NAMES,
    SPEAKER_WORDS,
    STARTS,
    USING,
    USING_AFTER,
    WANTING,
    Mode,
)
from chatbot.nlu.answers import longest_at, words_of
from chatbot.nlu.coref import Discourse, Role
from chatbot.nlu.mentions import Mention, MentionKind
from kb.frames import SPEAKER
from kb.lexicon import Lexicon, colour_of, number_value, size_of, verb_action
from kb.lexicon_words import CONTAINER_WORDS

__all__ = ["Fragment", "Mode", "Part", "Said", "adds_to_task", "read_fragment",
           "remember_fragment", "with_qualities_joined"]


class Part(StrEnum):
    """What a word or phrase of a fragment is in a task."""

    PERSON = "person"
    THING = "thing"
    PLACE = "place"
    NUMBER = "number"
    QUALITY = "quality"
    """A colour or size said of "one": "the blue one"."""


@dataclass(frozen=True)
class Said:
    """One thing a fragment names."""

    part: Part
    name: str | None = None
    """The KB name of a person, thing or place ("speaker" for me)."""
    number: int | None = None
    colour: str | None = None
    size: str | None = None
    definite: bool | None = None
    """"the" (True) or "a" (False) before a thing; None when neither was said."""
    negated: bool = False
    """Taken back: "not James", "not the blue one", "not two"."""
    source: bool = False
    """A place said with "from"."""
    whose: bool = False
    """A person said as whose part of the task it is ("make *James's* a coke", "make
    *mine* a beer"): it picks the frame, and is no new recipient."""
    owner: str | None = None
    """Whose the thing is: "his own cup", "her own one"."""
    partitive: bool = False
    """A number said of the task's things: "one of them should be green"."""
    singular: bool = False
    """A quality said of "one", not "ones": "just the red one" of two books is one."""


@dataclass(frozen=True)
class Fragment:
    """What a fragment does, and what it names, in word order."""

    mode: Mode
    said: tuple[Said, ...]

    @property
    def positive(self) -> tuple[Said, ...]:
        return tuple(s for s in self.said if not s.negated)

    @property
    def negated(self) -> tuple[Said, ...]:
        return tuple(s for s in self.said if s.negated)


@dataclass
class _Reading:
    """The state of reading one fragment, word by word."""

    lexicon: Lexicon
    discourse: Discourse
    said: list[Said] = field(default_factory=list)
    modes: set[Mode] = field(default_factory=set)
    negate: bool = False
    preposition: str | None = None
    article: bool | None = None
    colour: str | None = None
    size: str | None = None
    number: int | None = None
    owner: str | None = None
    partitive: bool = False
    singular: bool = False
    opening: Mode | None = None
    """What the word opening the fragment does ("and ..."), unless it says an order."""

    def add(self, said: Said) -> None:
        self.said.append(said)
        self.negate, self.preposition, self.article = False, None, None
        self.colour = self.size = self.number = self.owner = None
        self.partitive = self.singular = False

    def flush(self) -> None:
        """Say the adjectives and the number read so far as their own part."""
        if self.colour or self.size or self.owner:
            self.add(Said(Part.QUALITY, None, self.number, self.colour, self.size,
                          self.article, self.negate, owner=self.owner,
                          partitive=self.partitive, singular=self.singular))
        elif self.number is not None:
            self.add(Said(Part.NUMBER, number=self.number, negated=self.negate,
                          partitive=self.partitive))


def read_fragment(
    text: str, lexicon: Lexicon, discourse: Discourse, *, correcting: bool = False
) -> Fragment | None:
    """Return the fragment a reply is; None if a word of it fits no fragment.

    ``correcting``: a lead-in ("no wait", "sorry") said it corrects the task.
    """
    words = fragment_words(text, lexicon)
    if _says_where(words):
        return None  # "Mary is in the kitchen too" is a statement, not more of the task
    reading = _Reading(lexicon, discourse)
    index = 0
    while index < len(words):
        used = _read_at(words, index, reading)
        if used is None:
            return None
        index += used
    reading.flush()
    said = _without_stray_ones(reading.said, words)
    if Mode.SWAP in reading.modes:
        return Fragment(Mode.SWAP, tuple(said))
    if not said:
        return None
    mode = _mode_of(reading.modes, said, correcting, reading.opening)
    people = [s for s in said if s.part is Part.PERSON and not s.negated]
    if mode is None and len(people) == 1 and all(
        s.part in (Part.QUALITY, Part.NUMBER) for s in said if s is not people[0]
    ) and len(said) > 1:
        # "the big ones for her": her part of the task, told better
        said = [replace(s, whose=True) if s is people[0] else s for s in said]
        mode = Mode.REPLACE
    if mode is Mode.ADD and all(s.part is Part.QUALITY and s.number is None for s in said) and (
        not adds_to_task(text)
    ):
        mode = Mode.REPLACE  # "and green ones": the things of the task, told better
    return Fragment(mode, tuple(said)) if mode is not None else None


def _says_where(words: list[str]) -> bool:
    """Return True if the words say where something is: "is in", "are on"."""
    return any(
        a in ("is", "are", "was", "were") and b in ("in", "on", "at", "under", "near", "inside")
        for a, b in zip(words, words[1:], strict=False)
    )


def _read_at(words: list[str], index: int, reading: _Reading) -> int | None:
    """Read the words at ``index``; return how many were used, None if they fit nothing."""
    word = words[index]
    if word in PRAISE:
        return 1  # "a beer would be great": how welcome it is, no size
    if index == 0 and word in STARTS:
        reading.opening = STARTS[word]  # weighed after "first" and "last" (_mode_of)
        return 1
    if word == "then" and index == len(words) - 1 and index > 0:
        reading.modes.add(Mode.REPLACE)  # "on the guest bed then": in that case, this
        return 1
    marker = _marker_at(words, index)
    if marker is not None:
        length, mode = marker
        reading.modes.add(mode)
        return length
    if word in NEGATIONS:
        reading.flush()
        reading.negate = True
        return 1
    same_place = same_place_at(words, index)
    if same_place:
        return same_place  # "and two cups next to them": where the task puts its things
    if word in ARTICLES:
        reading.article = ARTICLES[word]
        return 1
    if word in PREPOSITIONS:
        reading.flush()
        reading.preposition = word
        return 1
    if word in ONE:
        return _read_one(words, index, reading)
    if word in KIND_WORDS and (reading.colour or reading.size or reading.owner or (
        index > 0 and words[index - 1] in ARTICLES
    )):
        reading.flush()  # "the green kind": the green one
        return 1
    if word in ANY_WORDS and words[index + 1 : index + 2] and words[index + 1] in QUALITY_NAMES:
        reading.colour = ANY_QUALITY if words[index + 1] in ("colour", "color") else None
        reading.size = ANY_QUALITY if words[index + 1] == "size" else None
        reading.flush()  # "any colour": whichever one
        return 2
    if reading.number is not None and word == "of" and words[index + 1 : index + 2] and (
        words[index + 1] in OF_THEM
    ):
        reading.partitive = True  # "one of them": part of the things the task has
        return 2
    if (colour_of(word) or size_of(word)) and _names_a_thing(words, index, reading):
        sense = reading.lexicon.sense(word)
        assert sense is not None
        _read_phrase(sense.name, sense.top, reading)
        return 1
    if colour_of(word) or size_of(word):
        reading.colour = reading.colour or colour_of(word)
        reading.size = reading.size or size_of(word)
        return 1
    number = number_value([word])
    if number is not None:
        reading.flush()
        reading.number = number
        return 1
    if word in USING and all(w in USING_AFTER for w in words[:index]) and index + 1 < len(words):
        reading.modes.add(Mode.REPLACE)  # "oh and use the red cup": the cup meant
        return 1
    if word == "make" and index + 1 < len(words) and _whose(words[index + 1], reading):
        reading.modes.add(Mode.REPLACE)  # "make James's a coke": his, a coke instead
        return 1
    whose = _whose(word, reading)
    if whose is not None and words[index + 1 : index + 2] == ["own"]:
        reading.owner = whose  # "his own cup": whose the thing is, not who it is for
        return 2
    after = words[index + 2 : index + 3] if words[index + 1 : index + 2] == ["is"] else (
        words[index + 1 : index + 2])
    if whose is not None and (not after or after[0] in ARTICLES):  # "mine('s) a green one"
        reading.flush()
        reading.add(Said(Part.PERSON, whose, negated=reading.negate, whose=True))
        return 1
    if word in SPEAKER_WORDS:
        reading.add(Said(Part.PERSON, SPEAKER, negated=reading.negate))
        return 1
    if word in PEOPLE_PRONOUNS:
        return _read_person_pronoun(word, index, reading)
    container = any(w in CONTAINER_WORDS for w in (word, word[:-1], word[:-2]))
    if container and words[index + 1 : index + 2] == ["of"] and index + 2 < len(words):
        return 2  # "a glass of water": the water, whatever holds it ("glass" is a cup)
    if word in CONTAINER_WORDS and reading.lexicon.sense(word) is None:
        return 1  # "a big bottle (of water)": what it comes in says nothing of the task
    match = longest_at(words, index, reading.lexicon)
    if match is not None:
        length, sense = match
        _read_phrase(sense.name, sense.top, reading)
        return length
    if word in FILLERS or word in WANTING:
        return 1
    named = named_with_one(words, index, reading.lexicon, reading.discourse)
    if named is not None:  # "the guest one": the guest bed, not the one the task has
        _read_phrase(named.name, named.top, reading)
        reading.modes.add(Mode.REPLACE)
        return 2
    if verb_action(word) is not None and index == _first_word(words) and (
        {"first", "last"} & set(words[index + 1 :])
    ):
        return 1  # "and bring the water first": which part of the task comes first
    if verb_action(word) is not None:
        return None  # a verb of its own: a command, not a fragment
    return None


def _first_word(words: list[str]) -> int:
    """Return where the words begin after the words that open a line ("and", "oh")."""
    index = 0
    while index < len(words) and (words[index] in STARTS or words[index] in FILLERS):
        index += 1
    return index


_OWN_PRONOUNS = {"mine": "i", "hers": "she", "his": "he", "theirs": "they"}


def _whose(word: str, reading: _Reading) -> str | None:
    """Return the person whose part of the task a word names ("James's", "mine",
    "hers"); None for any other word."""
    if word == "mine":
        return SPEAKER
    if word in _OWN_PRONOUNS:
        pronoun = Mention(MentionKind.PRONOUN, _OWN_PRONOUNS[word], 0, 1)
        found = reading.discourse.resolve(pronoun, Role.PERSON)
        return found.name if found is not None else None
    if not word.endswith("'s"):
        return None
    sense = reading.lexicon.sense(word[:-2])
    return sense.name if sense is not None and sense.top == "human" else None


def _marker_at(words: list[str], index: int) -> tuple[int, Mode] | None:
    for length in (4, 3, 2, 1):
        key = tuple(words[index : index + length])
        if len(key) == length and key in MARKERS:
            return length, MARKERS[key]
    return None


def _names_a_thing(words: list[str], index: int, reading: _Reading) -> bool:
    """Return True for a colour that is a thing too when no noun follows: "an orange too"."""
    if reading.lexicon.sense(words[index]) is None:
        return False
    after = words[index + 1] if index + 1 < len(words) else ""
    return after not in ONE and longest_at(words, index + 1, reading.lexicon) is None


def _read_one(words: list[str], index: int, reading: _Reading) -> int:
    """ "the blue one" is a quality of the last thing; "one, not two" a number."""
    before = words[index - 1] if index > 0 else ""
    if reading.colour or reading.size or before in ARTICLES or before in ("other", "another"):
        reading.singular = words[index] == "one" and bool(reading.colour or reading.size)
        reading.flush()
    elif reading.number is None:
        reading.number = 1
    return 1


def _read_person_pronoun(word: str, index: int, reading: _Reading) -> int | None:
    pronoun = Mention(MentionKind.PRONOUN, word, 0, index + 1)
    found = reading.discourse.resolve(pronoun, Role.PERSON)
    if found is None or found.name is None:
        return None
    reading.flush()
    reading.add(Said(Part.PERSON, found.name, negated=reading.negate))
    return 1


def _read_phrase(name: str, top: str, reading: _Reading) -> None:
    if top == "human":
        reading.flush()
        reading.add(Said(Part.PERSON, name, negated=reading.negate))
    elif top in ("room", "furniture"):
        reading.flush()
        last = reading.said[-1] if reading.said else None
        if top == "room" and reading.preposition == "in" and last is not None and (
            last.part is Part.PLACE and reading.lexicon.sense(last.name or "") is not None
            and is_furniture(last.name, reading.lexicon)
        ):
            reading.preposition = None
            return  # "the bed in the bedroom": which bed, not a second place
        source = reading.preposition == "from"
        reading.add(Said(Part.PLACE, name, negated=reading.negate, source=source))
    else:
        reading.add(Said(Part.THING, name, reading.number, reading.colour, reading.size,
                         reading.article, reading.negate, owner=reading.owner))


def _without_stray_ones(said: list[Said], words: list[str]) -> list[Said]:
    """Return the parts without a bare "one" beside others ("a green one if there is one")."""
    numbers = [s for s in said if s.part is Part.NUMBER]
    if not any(s.part is not Part.NUMBER for s in said) or len(numbers) > 1:
        return said
    # only a "one" whose being is in doubt is stray ("if there is one"); "and one for
    # James" counts one
    stray = any(
        word == "one" and index and words[index - 1] in _ONE_IN_DOUBT
        for index, word in enumerate(words)
    )
    return [s for s in said if not (s.part is Part.NUMBER and s.number == 1 and stray)]


_ONE_IN_DOUBT = frozenset({"is", "'s", "are", "any", "have", "has", "got", "find", "see"})


def _mode_of(
    modes: set[Mode], said: list[Said], correcting: bool, opening: Mode | None = None
) -> Mode | None:
    for order in (Mode.FIRST, Mode.LAST):
        if order in modes and not modes - {order} and not any(s.negated for s in said):
            return order  # "and bring the water first": which part comes first
    modes = modes | ({opening} if opening is not None else set())
    if Mode.EACH in modes and all(s.part in (Part.NUMBER, Part.QUALITY) for s in said):
        return Mode.EACH
    if any(s.partitive for s in said):
        return Mode.REPLACE  # "and two of them": the task's things, counted again
    if Mode.REPLACE in modes or any(s.negated for s in said):
        return Mode.REPLACE
    if Mode.ADD in modes:
        return Mode.ADD
    counted_for = [b for a, b in zip(said, said[1:], strict=False)
                   if a.part in (Part.NUMBER, Part.QUALITY) and a.number and b.part is Part.PERSON]
    if counted_for and all(s.part in (Part.NUMBER, Part.QUALITY, Part.PERSON) for s in said):
        return Mode.REPLACE  # "two for Mary and one for James": the task shared out so
    if correcting or all(s.part in (Part.NUMBER, Part.QUALITY) for s in said):
        # "no wait, Mary", "the blue one", "three": the task, told better
        return Mode.REPLACE
    things = [s for s in said if s.part is Part.THING]
    if len(things) == 1 and said[0] is things[0] and all(
        s.part is Part.QUALITY and s.number in (None, 1) for s in said[1:]
    ):
        return Mode.REFINE  # "an apple, the green kind": the kind asked for, told better
    return None


_ADDING_ENDS = (("too",), ("as", "well"), ("also",), ("after", "that"), ("afterwards",))


def adds_to_task(text: str) -> bool:
    """Return True for a command said as more of the task: "bring me the beer too"."""
    words = tuple(w for w in words_of(text) if w not in ("please", "pls", "plz", "thanks"))
    pairs = zip(words, words[1:], strict=False)
    if "another" in words or any(a == "one" and b == "more" for a, b in pairs):
        return True  # "give another coke to Mary": one more than the task has
    return any(words[-len(end) :] == end for end in _ADDING_ENDS)


def with_qualities_joined(fragment: Fragment) -> Fragment:
    """Return the fragment with a quality said apart given to the thing before it ("the
    book I meant is the blue one": the blue book)."""
    out: list[Said] = []
    for said in fragment.said:
        last = out[-1] if out else None
        if (said.part is Part.QUALITY and last is not None and last.part is Part.THING
                and not said.negated):
            out[-1] = replace(last, colour=said.colour or last.colour,
                              size=said.size or last.size, owner=said.owner or last.owner)
            continue
        out.append(said)
    return Fragment(fragment.mode, tuple(out))


def remember_fragment(discourse: Discourse, fragment: Fragment, lexicon: Lexicon) -> None:
    """Save the people and things a fragment names as antecedents ("not Jamie, Mary" ...
    "she's on the sofa")."""
    for part in fragment.positive:
        if part.name is None or part.part not in (Part.PERSON, Part.THING, Part.PLACE):
            continue
        top = lexicon.top_of(part.name)
        entity = part.name in lexicon.entity_tops
        discourse.remember(
            Mention(
                MentionKind.ENTITY if entity else MentionKind.TYPE,
                part.name.replace("_", " "),
                0,
                0,
                name=part.name,
                top=top,
                plural=(part.number or 1) > 1,
                gender=lexicon.gender_of(part.name),
                number=part.number,
                colour=part.colour,
                size=part.size,
            )
        )
