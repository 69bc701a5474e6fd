"""The phrases of a statement: who or what it is about, and the place it names.

Read word by word against the lexicon: "the white bowl", "Mary's cup", "her bowl",
"she" (from what was said before), "a guy called Peter", "in the guest room", "on the
bed in the bedroom"; a slip of the keys is read as the one known word it is near.
"""

from __future__ import annotations

from chatbot.nlu.answers import Phrase, longest_at, with_adjectives
from chatbot.nlu.coref import Discourse, Role
from chatbot.nlu.mentions import Mention, MentionKind
from chatbot.nlu.spelling import nearest_word
from chatbot.nlu.statement_words import (
    COPULAS,
    NOT_NAMES,
    PLACE_PREPOSITIONS,
    POSSESSIVES,
    RELATIONS,
    TRAILING,
)
from chatbot.nlu.told import Told, Word
from chatbot.nlu.wordtests import is_attribute_text
from kb.frames import SPEAKER
from kb.lexicon import Lexicon, Sense, verb_action


def subject_at(
    words: list[Word], start: int, lexicon: Lexicon, scratch: Discourse, named: bool = False
) -> tuple[Told, int] | None:
    """Return who or what a clause is about from ``start``, and where the phrase ends."""
    index = start
    lowers = [w.lower for w in words]
    while index < len(words) and (
        lowers[index] in ("the", "a", "an", "some", "this", "these")
        # "that cup is alex's"; "that is mine" has no noun after it
        or lowers[index] in ("that", "those") and index + 1 < len(words)
        and lowers[index + 1] not in COPULAS
    ):
        index += 1
    if index >= len(words):
        return None
    word = lowers[index]
    owner: str | None = None
    if word in POSSESSIVES and index + 2 < len(words) and lowers[index + 1] in RELATIONS:
        # "my friend Tom", "my sister Lisa": the person, and what the word says of them
        said_name = words[index + 2]
        gender = RELATIONS[lowers[index + 1]]
        known = person_named(said_name, lexicon)
        if known is not None:
            return Told(Phrase(Sense(known, "human", True), index + 2), gender=gender), index + 3
        if is_new_name(said_name, lexicon, person_said=True):
            return Told(None, said_name.text.capitalize(), gender), index + 3
        return None
    if word in POSSESSIVES:
        owner = owner_of(word, lexicon, scratch)
        if owner is None:
            return None
        index += 1
    elif word in ("i", "we") and index + 1 < len(words) and lowers[index + 1] in (
        "am", "'m", "are", "'re"
    ):  # "I'm in the kitchen", "we're in the living room": the speaker
        return Told(Phrase(Sense(SPEAKER, "human", True), index)), index + 1
    elif word in ("she", "he", "it", "they"):
        return _pronoun_subject(word, index, lexicon, scratch)
    elif index + 1 < len(words) and lowers[index + 1] == "'s" and _is_possessive(
        words, index + 2, lexicon
    ):
        person = person_named(words[index], lexicon)
        if person is None:
            return None
        owner, index = person, index + 2
    if index >= len(words):
        return None
    person_said = index == start and _a_persons_state(lowers, index + 1)
    if owner is None and is_new_name(words[index], lexicon, person_said=person_said):
        return Told(None, words[index].text.capitalize()), index + 1
    found = _noun_at(lowers, index, lexicon)
    if found is None:
        return _ellipsis(lowers, start, index, owner, scratch) or _unknown_noun(
            words, start, index, owner, existential=named
        )
    index, length, sense = found
    if sense.top in ("room", "furniture") or sense.name == "robot":
        return None
    phrase = with_adjectives(lowers, index, sense)
    end = index + length
    if named and sense.top == "human" and not sense.is_entity:
        return _called(words, end, sense, lexicon)
    if sense.top == "human" and not sense.is_entity:
        return None  # "someone is in the kitchen": nobody the robot can serve
    return Told(phrase, owner=owner), end


def _noun_at(lowers: list[str], index: int, lexicon: Lexicon) -> tuple[int, int, Sense] | None:
    """Return (start, length, sense) of the noun at ``index``, past its adjectives and
    number ("two big red cups"); a slip of the keys is read as the one word it is near."""
    first = index
    while index < len(lowers):
        match = longest_at(lowers, index, lexicon) or _misspelt_at(lowers, index, lexicon)
        if match is not None:
            return index, match[0], match[1]
        word = lowers[index]
        if not is_attribute_text(word):
            break
        index += 1
    # "an orange": the colour word was the noun
    for back in range(index - 1, first - 1, -1):
        sense = lexicon.sense(lowers[back])
        if sense is not None:
            return back, 1, sense
    return None


def _misspelt_at(lowers: list[str], index: int, lexicon: Lexicon) -> tuple[int, Sense] | None:
    meant = nearest_word(lowers[index], lexicon)
    sense = lexicon.sense(meant) if meant is not None else None
    return (1, sense) if sense is not None else None


_PLACE_WORDS = frozenset({"in", "on", "at", "under", "near", "by", "next", "inside", "behind"})


def _unknown_noun(
    words: list[Word], start: int, index: int, owner: str | None, existential: bool = False
) -> tuple[Told, int] | None:
    """ "my phone is on the bed", "two towels are ...": a thing the robot has no word
    for, named back. A bare word first ("blorp is ...") is no thing said.
    ``existential``: after "there is", where a place follows the noun ("there's a towel
    on the guest bed") and an article makes it a noun ("there's blorp" is none)."""
    while index < len(words) and _is_adjective(words[index].lower):
        index += 1
    if index + 1 >= len(words):
        return None
    follows = words[index + 1].lower
    if follows not in COPULAS and not (existential and follows in _PLACE_WORDS):
        return None
    word = words[index].lower
    if not word.isalpha() or word in NOT_NAMES or (index == start and owner is None):
        return None
    return Told(None, owner=owner, unknown=word), index + 1


def _is_adjective(word: str) -> bool:
    return word not in ("a", "an") and is_attribute_text(word)


def _pronoun_subject(
    word: str, index: int, lexicon: Lexicon, scratch: Discourse
) -> tuple[Told, int] | None:
    pronoun = Mention(MentionKind.PRONOUN, word, 0, index)
    role = Role.THING if word == "it" else Role.ANY
    if word in ("she", "he"):
        role = Role.PERSON
    found = scratch.resolve(pronoun, role)
    if found is None or found.name is None or found.top is None:
        return None
    known = found.name in lexicon.entity_tops
    if found.top == "human" and not known:  # a person named earlier, new to the robot
        gender = found.gender or {"she": "female", "he": "male"}.get(word)
        return Told(None, found.name.capitalize(), gender), index + 1
    sense = Sense(found.name, found.top, known, found.plural)
    phrase = Phrase(sense, index, found.colour, found.size, found.number)
    return Told(phrase, owner=found.owner.name if found.owner else None, pronoun=True), index + 1


def _ellipsis(
    lowers: list[str], start: int, index: int, owner: str | None, scratch: Discourse
) -> tuple[Told, int] | None:
    """ "and the white one is in the kitchen": one of the kind said last."""
    end = index
    while end < len(lowers) and lowers[end] not in ("one", "ones"):
        end += 1
    if end >= len(lowers) or end - index > 2:
        return None
    found = scratch.resolve(Mention(MentionKind.PRONOUN, lowers[end], 0, end), Role.THING)
    if found is None or found.name is None:
        return None
    sense = Sense(found.name, "object", False, lowers[end] == "ones")
    phrase = with_adjectives(lowers, end, sense)
    return Told(Phrase(sense, start, phrase.colour, phrase.size, phrase.number),
                owner=owner), end + 1


def _called(
    words: list[Word], end: int, sense: Sense, lexicon: Lexicon
) -> tuple[Told, int] | None:
    """ "a guy called Peter": a new person with a name and perhaps a gender."""
    if end + 1 >= len(words) or words[end].lower not in ("called", "named"):
        return None
    name = words[end + 1]
    gender = lexicon.gender_of(sense.name)
    known = person_named(name, lexicon)
    if known is not None:
        return Told(Phrase(Sense(known, "human", True), end + 1)), end + 2
    if not name.lower.isalpha() or name.lower in NOT_NAMES:
        return None
    return Told(None, name.text.capitalize(), gender), end + 2


def place_at(
    words: list[Word], start: int, lexicon: Lexicon
) -> tuple[str, Sense, int, Sense | None] | None:
    """Return (preposition, place, end, room) of "in the kitchen" / "on the bed in the
    bedroom" at ``start``."""
    lowers = [w.lower for w in words]
    prep, index = _preposition(lowers, start)
    if prep is None:
        return None
    place, index = _place_phrase(lowers, index, lexicon)
    if place is None:
        return None
    room: Sense | None = None
    more, after = _preposition(lowers, index)
    if more is not None:
        second, end = _place_phrase(lowers, after, lexicon)
        if second is not None and second.top == "room" and place.top == "furniture":
            room, index = second, end
    return prep, place, index, room


def _preposition(lowers: list[str], start: int) -> tuple[str | None, int]:
    for prep in PLACE_PREPOSITIONS:
        size = len(prep.split())
        if " ".join(lowers[start : start + size]) == prep:
            return prep, start + size
    return None, start


def _place_phrase(lowers: list[str], start: int, lexicon: Lexicon) -> tuple[Sense | None, int]:
    index = start
    while index < len(lowers) and lowers[index] in ("the", "a", "an", "his", "her", "their",
                                                     "my", "our", "this", "that"):
        index += 1
    match = longest_at(lowers, index, lexicon) or (
        _misspelt_at(lowers, index, lexicon) if index < len(lowers) else None
    )
    if match is None:
        return None, start
    length, sense = match
    if sense.top not in ("room", "furniture"):
        return None, start
    return sense, index + length


def only_trailing(words: list[Word], start: int, lexicon: Lexicon) -> bool:
    """Return True where nothing but words that change no fact follow the place ("now",
    "in the evening", "with me", "with James")."""
    return all(
        w.lower in TRAILING or (
            index > start and words[index - 1].lower in ("with", "and")
            and person_named(w, lexicon) is not None
        )
        for index, w in enumerate(words[start:], start)
    )


def is_new_name(word: Word, lexicon: Lexicon, person_said: bool = False) -> bool:
    """Return True for a capitalised word that may be a person's name ("Lisa");
    ``person_said``: the words around it say it is a person ("my friend tom", "sarah is
    sitting on the sofa"), so a name typed in lower case is one too."""
    lower = word.lower
    return (
        (word.capital or person_said)
        and lower.isalpha()
        and 2 <= len(lower) <= 20
        and lower not in NOT_NAMES
        and lexicon.sense(lower) is None
        and verb_action(lower) is None
    )


def person_named(word: Word, lexicon: Lexicon) -> str | None:
    sense = lexicon.sense(word.lower)
    if sense is not None and sense.top == "human" and sense.is_entity:
        return sense.name
    return None


def _is_possessive(words: list[Word], index: int, lexicon: Lexicon) -> bool:
    """Return True where "Mary's" is followed by a thing ("Mary's cup"), not a verb."""
    lowers = [w.lower for w in words]
    match = longest_at(lowers, index, lexicon)
    if match is None and index + 1 < len(lowers) and lowers[index + 1] in COPULAS | {"'s"}:
        # "Mary's glasses are on the nightstand": a kind the robot has no word for yet
        return lowers[index].isalpha() and verb_action(lowers[index]) is None and (
            lowers[index] not in COPULAS
        )
    if match is None:
        index += 1
        match = longest_at(lowers, index, lexicon) if index < len(lowers) else None
    return match is not None and match[1].top == "object"


def owner_of(word: str, lexicon: Lexicon, scratch: Discourse) -> str | None:
    if word in ("my", "our"):
        return SPEAKER
    pronoun = {"her": "her", "his": "him", "their": "them"}.get(word)
    if pronoun is None:
        return None
    found = scratch.resolve(Mention(MentionKind.PRONOUN, pronoun, 0, 0), Role.PERSON)
    return found.name if found is not None else None


# What only a person is doing where they are ("sarah is sitting on the sofa").
_PERSONS_STATES = frozenset(
    {"sitting", "standing", "lying", "sleeping", "waiting", "reading", "watching", "working",
     "napping", "resting", "playing", "relaxing", "chilling", "studying", "cooking", "eating",
     "hanging", "lounging", "staying", "hiding", "snoozing", "dozing", "sat", "stood"}
)


def _a_persons_state(lowers: list[str], index: int) -> bool:
    """Return True where the words from ``index`` say what a person is doing ("is
    sitting", "'s reading", "is my sister")."""
    said = lowers[index : index + 3]
    if not said or said[0] not in ("is", "'s", "was"):
        return False
    rest = [w for w in said[1:] if w not in ("still", "just", "now", "probably")]
    return bool(rest) and (rest[0] in _PERSONS_STATES or rest[0] in POSSESSIVES)
