"""Replies with no verb that edit the last task: "Mary too", "actually three", "not James, Mary".

A fragment is read word by word against the lexicon, as answers are: the people,
things, places, numbers and qualities it names, which of them it takes back ("not
James", "one, not two"), and what it does with the rest: adds a task like the last
("and a beer for me", "Jamie wants one too"), rewrites the last ("make that two", "no,
the red one") or swaps two ("the other way round"). A word it cannot place makes the
line no fragment: it is read as a command or a statement instead.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum

from chatbot.nlu.answers import longest_at, words_of
from chatbot.nlu.coref import Discourse, Role
from chatbot.nlu.mentions import Mention, MentionKind
from chatbot.nlu.spelling import MIN_LENGTH, slips_between
from kb.frames import SPEAKER
from kb.lexicon import Lexicon, colour_of, number_value, size_of, verb_action


class Mode(StrEnum):
    """What a fragment does to the last task."""

    ADD = "add"
    """One more task like the last, with what the fragment names ("Mary too")."""
    REPLACE = "replace"
    """The last task with what the fragment names instead ("actually three")."""
    SWAP = "swap"
    """The things of the last two tasks exchanged ("the other way round")."""
    FIRST = "first"
    """The tasks with what the fragment names done before the others ("the water first")."""
    LAST = "last"
    """The tasks with what the fragment names done after the others ("Mary last")."""
    REFINE = "refine"
    """A kind of the thing asked for, said alone: "a pepsi" after "something to drink"."""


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


_MARKERS: dict[tuple[str, ...], Mode] = {
    ("too",): Mode.ADD,
    ("also",): Mode.ADD,
    ("as", "well"): Mode.ADD,
    ("same", "for"): Mode.ADD,
    ("the", "same", "for"): Mode.ADD,
    ("another",): Mode.ADD,
    ("more",): Mode.ADD,
    ("plus",): Mode.ADD,
    ("after", "that"): Mode.ADD,
    ("afterwards",): Mode.ADD,
    ("after",): Mode.ADD,
    ("either",): Mode.ADD,
    ("no",): Mode.REPLACE,
    ("actually",): Mode.REPLACE,
    ("instead",): Mode.REPLACE,
    ("rather",): Mode.REPLACE,
    ("i", "meant"): Mode.REPLACE,
    ("i", "mean"): Mode.REPLACE,
    ("meant",): Mode.REPLACE,
    ("make", "it"): Mode.REPLACE,
    ("make", "that"): Mode.REPLACE,
    ("make", "them"): Mode.REPLACE,
    ("change", "it", "to"): Mode.REPLACE,
    ("change", "that", "to"): Mode.REPLACE,
    ("only",): Mode.REPLACE,
    ("better",): Mode.REPLACE,
    ("sorry",): Mode.REPLACE,
    ("other", "way", "round"): Mode.SWAP,
    ("other", "way", "around"): Mode.SWAP,
    ("the", "other", "way", "round"): Mode.SWAP,
    ("the", "other", "way", "around"): Mode.SWAP,
    ("swap", "them"): Mode.SWAP,
    ("switch", "them"): Mode.SWAP,
    ("vice", "versa"): Mode.SWAP,
    ("first",): Mode.FIRST,
    ("before", "that"): Mode.FIRST,
    ("last",): Mode.LAST,
    ("at", "the", "end"): Mode.LAST,
}
_STARTS: dict[str, Mode] = {"and": Mode.ADD, "then": Mode.ADD}
"""Words that add to the task only when they open the fragment ("and for Mary?")."""
_NEGATIONS = frozenset({"not", "n't", "nope"})
_PREPOSITIONS = frozenset({"for", "to", "from", "on", "in", "into", "onto", "at", "with"})
_ARTICLES = {"the": True, "this": True, "that": True, "a": False, "an": False}
_ONE = frozenset({"one", "ones"})
_PEOPLE_PRONOUNS = frozenset({"him", "her", "he", "she"})
_SPEAKER = frozenset({"me", "myself", "i", "us"})
_WANTING = frozenset({"wants", "want", "wanted", "needs", "need", "would", "like", "likes",
                      "gets", "'d", "could", "use", "have", "has", "should", "too"})
"""Verbs of wanting that say who a thing is for: "Jamie wants one too"."""
_FILLERS = frozenset({"please", "pls", "plz", "oh", "ok", "okay", "so", "just", "if", "there",
                      "is", "are", "it", "them", "they", "that's", "it's", "well", "yes",
                      "yeah", "hmm", "um", "wait", "again", "then", "of", "one", "ones",
                      "quick", "while", "you're", "at", "as", "all", "ah", "now", "way",
                      "round", "around", "same", "thing", "be", "fine", "will", "do", "for",
                      "and", "but", "or", "some"})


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

    def add(self, said: Said) -> None:
        self.said.append(said)
        self.negate, self.preposition, self.article = False, None, None
        self.colour = self.size = self.number = None

    def flush(self) -> None:
        """Say the adjectives and the number read so far as their own part."""
        if self.colour or self.size:
            self.add(Said(Part.QUALITY, None, self.number, self.colour, self.size,
                          self.article, self.negate))
        elif self.number is not None:
            self.add(Said(Part.NUMBER, number=self.number, negated=self.negate))


def read_fragment(
    text: str, lexicon: Lexicon, discourse: Discourse, *, correcting: bool = False
) -> Fragment | None:
    """Return the fragment a reply is; None if a word of it fits no fragment.

    ``correcting``: a lead-in ("no wait", "sorry") said it corrects the task.
    """
    words = _mended(words_of(text), lexicon)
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
    mode = _mode_of(reading.modes, said, correcting)
    return Fragment(mode, tuple(said)) if mode is not None else None


def _says_where(words: list[str]) -> bool:
    """Return True if the words say where something is: "is in", "are on"."""
    return any(
        a in ("is", "are", "was", "were") and b in ("in", "on", "at", "under", "near", "inside")
        for a, b in zip(words, words[1:], strict=False)
    )


def _mended(words: list[str], lexicon: Lexicon) -> list[str]:
    """Return the words with a slip in a word of a known phrase mended ("the dinning
    table"): only a word no rule here knows, one slip from exactly one phrase word."""
    vocabulary = {w for phrase in (*lexicon.type_words, *lexicon.entity_words)
                  for w in phrase.split()}
    known = (vocabulary | _FILLERS | _WANTING | _NEGATIONS | _PREPOSITIONS | set(_ARTICLES)
             | {w for marker in _MARKERS for w in marker})
    out = []
    for word in words:
        if len(word) < MIN_LENGTH or word in known or not word.isalpha() or _is_word(word):
            out.append(word)
            continue
        near = [w for w in vocabulary if slips_between(word, w, 1) <= 1]
        out.append(near[0] if len(near) == 1 else word)
    return out


def _is_word(word: str) -> bool:
    """Return True for a colour, a size, a number or a verb: no slip to mend."""
    return bool(colour_of(word) or size_of(word) or number_value([word]) is not None
                or verb_action(word) is not None)


def _read_at(words: list[str], index: int, reading: _Reading) -> int | None:
    """Read the words at ``index``; return how many were used, None if they fit nothing."""
    word = words[index]
    if index == 0 and word in _STARTS:
        reading.modes.add(_STARTS[word])
        return 1
    if word == "then" and index == len(words) - 1 and index > 0:
        reading.modes.add(Mode.REPLACE)  # "on the guest bed then": in that case, this
        return 1
    marker = _marker_at(words, index)
    if marker is not None:
        length, mode = marker
        reading.modes.add(mode)
        return length
    if word in _NEGATIONS:
        reading.flush()
        reading.negate = True
        return 1
    if word in _ARTICLES:
        reading.article = _ARTICLES[word]
        return 1
    if word in _PREPOSITIONS:
        reading.flush()
        reading.preposition = word
        return 1
    if word in _ONE:
        return _read_one(words, index, reading)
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
    if word in _SPEAKER:
        reading.add(Said(Part.PERSON, SPEAKER, negated=reading.negate))
        return 1
    if word in _PEOPLE_PRONOUNS:
        return _read_person_pronoun(word, index, reading)
    match = longest_at(words, index, reading.lexicon)
    if match is not None:
        length, sense = match
        _read_phrase(sense.name, sense.top, reading)
        return length
    if word in _FILLERS or word in _WANTING:
        return 1
    if verb_action(word) is not None:
        return None  # a verb of its own: a command, not a fragment
    return None


def _marker_at(words: list[str], index: int) -> tuple[int, Mode] | None:
    for length in (4, 3, 2, 1):
        key = tuple(words[index : index + length])
        if len(key) == length and key in _MARKERS:
            return length, _MARKERS[key]
    return None


def _names_a_thing(words: list[str], index: int, reading: _Reading) -> bool:
    """Return True for a colour that is a thing too when no noun follows: "an orange too"."""
    if reading.lexicon.sense(words[index]) is None:
        return False
    after = words[index + 1] if index + 1 < len(words) else ""
    return after not in _ONE and longest_at(words, index + 1, reading.lexicon) is None


def _read_one(words: list[str], index: int, reading: _Reading) -> int:
    """ "the blue one" is a quality of the last thing; "one, not two" a number."""
    before = words[index - 1] if index > 0 else ""
    if reading.colour or reading.size or before in _ARTICLES or before in ("other", "another"):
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
        source = reading.preposition == "from"
        reading.add(Said(Part.PLACE, name, negated=reading.negate, source=source))
    else:
        reading.add(Said(Part.THING, name, reading.number, reading.colour, reading.size,
                         reading.article, reading.negate))


def _without_stray_ones(said: list[Said], words: list[str]) -> list[Said]:
    """Return the parts without a bare "one" beside others ("a green one if there is one")."""
    numbers = [s for s in said if s.part is Part.NUMBER]
    if not any(s.part is not Part.NUMBER for s in said) or len(numbers) > 1:
        return said
    return [s for s in said if not (s.part is Part.NUMBER and s.number == 1 and "one" in words)]


def _mode_of(modes: set[Mode], said: list[Said], correcting: bool) -> Mode | None:
    for order in (Mode.FIRST, Mode.LAST):
        if order in modes and not modes - {order} and not any(s.negated for s in said):
            return order
    if Mode.REPLACE in modes or any(s.negated for s in said):
        return Mode.REPLACE
    if Mode.ADD in modes:
        return Mode.ADD
    if correcting or all(s.part in (Part.NUMBER, Part.QUALITY) for s in said):
        # "no wait, Mary", "the blue one", "three": the task, told better
        return Mode.REPLACE
    if len(said) == 1 and said[0].part is Part.THING:
        return Mode.REFINE
    return None


_ADDING_ENDS = (("too",), ("as", "well"), ("also",), ("after", "that"), ("afterwards",))


def adds_to_task(text: str) -> bool:
    """Return True for a command said as more of the task: "bring me the beer too"."""
    words = tuple(w for w in words_of(text) if w not in ("please", "pls", "plz", "thanks"))
    return any(words[-len(end) :] == end for end in _ADDING_ENDS)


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
