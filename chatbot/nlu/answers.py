"""Short replies in a dialogue: yes/no, cancel, corrections, answers to questions.

Answers are fragments ("the dining table", "in the kitchen", "she's my sister") that a
parser trained on commands reads badly, so they are matched word by word against the
lexicon instead: the longest known phrase wins. User words are only looked up here,
never passed on.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from enum import StrEnum

from kb.lexicon import Lexicon, Sense, colour_of, number_value, size_of

_WORD = re.compile(r"[a-z0-9]+(?:'[a-z]+)?")
YES = frozenset({"yes", "yeah", "yep", "yup", "sure", "ok", "okay", "right", "correct",
                 "exactly", "please", "affirmative", "fine", "alright", "go ahead", "do it",
                 "that's right", "yes please", "of course", "sounds good"})
NO = frozenset({"no", "nope", "nah", "negative", "no thanks", "wrong", "not really"})
CANCEL = (
    "never mind", "nevermind", "cancel", "forget it", "forget about it", "stop", "abort",
    "don't bother", "no need", "halt", "quit it",
)
DONT_KNOW = ("i don't know", "i dont know", "no idea", "not sure", "don't know", "dunno",
             "anywhere", "i have no idea", "no clue", "somewhere")
WHY = frozenset({"why", "why is that", "why that", "what are you doing", "explain",
                 "explain yourself", "what is the plan", "what's the plan", "how so"})
CORRECTION_STARTS = ("no,", "no ", "not ", "i meant ", "i mean ", "actually", "sorry,", "wait no",
                     "oh no,", "hmm no", "nope",
                     "sorry ", "rather ", "instead ")
_PERSON_WORDS = {"she": "female", "her": "female", "he": "male", "him": "male",
                 "woman": "female", "girl": "female", "man": "male", "boy": "male",
                 "sister": "female", "mother": "female", "daughter": "female",
                 "wife": "female", "aunt": "female", "brother": "male", "father": "male",
                 "son": "male", "husband": "male", "uncle": "male"}


_COURTESIES = frozenset({"thanks", "thx", "ty", "please", "pls", "plz", "robot", "mate"})


class Gist(StrEnum):
    """What a short reply does."""

    YES = "yes"
    NO = "no"
    CANCEL = "cancel"
    DONT_KNOW = "dont_know"
    WHY = "why"
    OTHER = "other"


def words_of(text: str) -> list[str]:
    """Return the lower-case words of a text (apostrophes kept inside words)."""
    return _WORD.findall(text.lower().replace("\u2019", "'"))


# The speaker will do the task themself: "I'll go and get them myself", "never mind, I
# can do it myself" (over the words of words_of).
_DOING_IT_MYSELF = re.compile(
    r"^(?:(?:on second thoughts?|actually|no|oh|ok|okay|never mind|nah|wait|hmm|sorry|"
    r"it\s*'s fine|its fine|that\s*'s ok|don\s*'t worry)\s+)*"
    r"(?:i\s*'ll|i\s+will|i\s+can|i\s*'m\s+going\s+to|i\s*'m\s+gonna|let\s+me|i\s*'d\s+rather)"
    r"(?:\s+just)?(?:\s+[a-z']+){1,6}\s+myself(?:\s+(?:then|later|now|thanks))?$"
)


# "... cancel it all", "forget the whole thing": every part of the task, wherever said
_ALL_CALLED_OFF = re.compile(
    r"\b(?:cancel|forget|scrap|drop|skip)\s+(?:it\s+all|them\s+all|everything|all\s+of\s+it|"
    r"the\s+lot|the\s+whole\s+thing|all\s+of\s+that)$"
)


_NOTHING_WANTED = frozenset({
    "nothing", "no", "nope", "nah", "really", "honestly", "thanks", "thank", "you", "i'm",
    "im", "i", "am", "fine", "ok", "okay", "all", "good", "just", "then", "actually",
    "after", "at", "for", "now", "needed", "need", "want", "'m"})


def gist(text: str) -> Gist:
    """Return whether a reply is a yes, a no, a cancel, an "I don't know" or anything else."""
    words = words_of(text)
    while len(words) > 1 and words[-1] in _COURTESIES:
        words = words[:-1]  # "yes thanks", "no thank you": the courtesy changes nothing
    if words[-2:] == ["thank", "you"] and len(words) > 2:
        words = words[:-2]
    phrase = " ".join(words)
    if phrase in YES:
        return Gist.YES
    if phrase in NO:
        return Gist.NO
    if any(phrase == c or phrase.startswith(c + " ") for c in CANCEL) or phrase in (
        "no never mind", "no cancel", "no stop", "no forget it"
    ):
        return Gist.CANCEL
    if _DOING_IT_MYSELF.search(phrase) or _ALL_CALLED_OFF.search(phrase):
        return Gist.CANCEL  # "on second thoughts I'll get them myself"
    if "nothing" in words and all(w in _NOTHING_WANTED for w in words):
        return Gist.CANCEL  # "no. nothing. I'm fine really": nothing is wanted after all
    if any(phrase.startswith(d) for d in DONT_KNOW):
        return Gist.DONT_KNOW
    if phrase in WHY:
        return Gist.WHY
    return Gist.OTHER


def is_correction(text: str) -> bool:
    """Return True for "no, the other cup", "I meant the red one", "not that one"."""
    lower = " ".join(text.lower().split())
    return lower.startswith(CORRECTION_STARTS) and gist(text) is Gist.OTHER


@dataclass(frozen=True)
class Phrase:
    """A known phrase found in a reply, with the adjectives and numbers said before it."""

    sense: Sense
    start: int
    colour: str | None = None
    size: str | None = None
    number: int | None = None
    other: bool = False
    """"the other one": the caller picks a different one."""


def known_phrases(text: str, lexicon: Lexicon) -> list[Phrase]:
    """Return the known phrases of a reply in order, longest match first at each word."""
    words = words_of(text)
    found: list[Phrase] = []
    index = 0
    while index < len(words):
        match = longest_at(words, index, lexicon)
        if match is None:
            index += 1
            continue
        length, sense = match
        found.append(with_adjectives(words, index, sense))
        index += length
    return found


def longest_at(words: list[str], index: int, lexicon: Lexicon) -> tuple[int, Sense] | None:
    """Return (words used, sense) of the longest known phrase at ``index``, or None."""
    for length in range(min(lexicon.max_phrase_words, len(words) - index), 0, -1):
        phrase = " ".join(words[index : index + length])
        adjective = colour_of(phrase) or size_of(phrase) or phrase in _FILLER
        if length == 1 and adjective and not _colour_as_kind(words, index, lexicon):
            continue
        sense = lexicon.sense(phrase)
        if sense is not None:
            return length, sense
    return None


def _colour_as_kind(words: list[str], index: int, lexicon: Lexicon) -> bool:
    """Return True for a colour that names a kind, with no known thing after it to
    describe ("an orange", "the orange on the counter"; not "the orange cup")."""
    word = words[index]
    if not colour_of(word) or lexicon.sense(word) is None:
        return False
    if index == 0 or words[index - 1] not in _BEFORE_A_KIND:
        return False  # "orange" alone may answer "which colour?"
    following = words[index + 1] if index + 1 < len(words) else None
    return following is None or (
        following not in ("one", "ones") and longest_at(words, index + 1, lexicon) is None
    )


_BEFORE_A_KIND = frozenset({"a", "an", "the", "some", "another", "my", "your", "his", "her",
                            "their", "our", "that", "this"})


_FILLER = frozenset({"it", "one", "the", "a", "an", "is", "in", "on", "other", "thing"})


def with_adjectives(words: list[str], index: int, sense: Sense) -> Phrase:
    """Return the phrase at ``index`` with the colour, size and number said before it."""
    colour = size = None
    numbers: list[str] = []
    other = False
    back = index - 1
    while back >= 0 and words[back] not in ("in", "on", "at", "from", "to", "is", "and"):
        word = words[back]
        colour = colour or colour_of(word)
        size = size or size_of(word)
        if number_value([word]) is not None and word not in ("a", "an"):
            numbers.insert(0, word)
        other = other or word in ("other", "another", "different")
        back -= 1
    return Phrase(sense, index, colour, size, number_value(numbers) if numbers else None, other)


def adjectives_only(text: str) -> tuple[str | None, str | None, bool]:
    """Return (colour, size, other) of a reply that names no thing: "the red one"."""
    words = words_of(text)
    colour = next((colour_of(w) for w in words if colour_of(w)), None)
    size = next((size_of(w) for w in words if size_of(w)), None)
    return colour, size, any(w in ("other", "another", "different") for w in words)


def first_place(text: str, lexicon: Lexicon) -> Sense | None:
    """Return the first room or piece of furniture a reply names ("in the kitchen")."""
    return next(
        (p.sense for p in known_phrases(text, lexicon) if p.sense.top in ("room", "furniture")),
        None,
    )


def gender_in(text: str) -> str | None:
    """Return "female"/"male" if a reply about a person says which ("she is my sister")."""
    return next((_PERSON_WORDS[w] for w in words_of(text) if w in _PERSON_WORDS), None)
