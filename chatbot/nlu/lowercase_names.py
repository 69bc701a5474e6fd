"""A name typed in lower case where only a person can stand: "meet lisa in the guest
room", "find sarah in the kitchen", "give lisa a cup".

The models learnt names from capitalised text, so "meet lisa" is read as one noun and
"give lisa a cup" loses its recipient. A word the house does not know, right after a
verb of meeting or finding someone and before a place, or right after a verb of
handing and before the thing handed, can only be a person: it is capitalised before
parsing (the robot then asks who they are, or looks where the command says). A word a
slip away from a known one is left to the spelling mender, and a plural ("find keys
in ...") is a thing. A known person's name typed in lower case ("give jamie a bowl") is
capitalised too.
"""

from __future__ import annotations

import re

from chatbot.nlu.spelling import nearest_word
from chatbot.nlu.statement_words import RELATIONS
from kb.lexicon import Lexicon

_PERSON_VERBS = r"meet|join|visit|greet|approach|find|locate|look\s+for|search\s+for"
_HANDING_VERBS = r"give|hand|pass|bring|take|get|fetch|offer"
_PLACE_NEXT = r"in|at|on|near|by|beside|next|and|too|also|as|first|then|now|please|again|,|\.|$"
_THING_NEXT = r"a|an|the|some|my|his|her|their|your|one|two|three|four|another|this|that"
_KIN = "|".join(sorted(RELATIONS, key=len, reverse=True))
_SAID_OF = r"is|was|'s|wants|needs|would|has|and|who|in|at|on"
_CANDIDATE = (
    rf"\b(?P<verb>{_PERSON_VERBS})\s+(?P<name>[a-z]{{3,}})(?=\s*(?:{_PLACE_NEXT})\b|\s*[,.]|\s*$)"
    rf"|\b(?P<hverb>{_HANDING_VERBS})\s+(?P<hname>[a-z]{{3,}})(?=\s+(?:{_THING_NEXT})\b)"
    # "my friend tom is on the sofa": who someone is to the speaker, then their name
    rf"|\b(?:my|our|your)\s+(?:{_KIN})\s+(?P<kname>[a-z]{{3,}})(?=\s+(?:{_SAID_OF})\b|\s*[,.]|\s*$)"
)
_PATTERN = re.compile(_CANDIDATE)
_NOT_NAMES = frozenset(
    {"the", "a", "an", "me", "him", "her", "them", "us", "you", "it", "one", "some", "out",
     "back", "over", "here", "there", "something", "anything", "someone", "anyone",
     "everyone", "everything", "all", "both", "each", "this", "that", "these", "those",
     "up", "down", "away", "around", "please", "now", "again", "too", "also", "just",
     "my", "his", "their", "your", "our", "whoever", "somebody", "anybody", "people",
     "any", "another", "two", "three", "more", "then", "first", "quickly"}
)


def with_names_capitalised(text: str, lexicon: Lexicon) -> str:
    """Return ``text`` with each lower-case word that can only be a person's name
    capitalised ("meet lisa" -> "meet Lisa"), and a known person's name with an "s" and
    no apostrophe before a thing said as whose it is ("alexs cup" -> "Alex's cup")."""
    text = _PATTERN.sub(lambda match: _capitalised(match, lexicon), text)
    text = _OWNER_UNMARKED.sub(lambda match: _owner_marked(match, lexicon), text)
    return _LOWER_WORD.sub(lambda match: _known_name(match.group(0), lexicon), text)


_LOWER_WORD = re.compile(r"\b[a-z]{3,}\b(?!')")


def _known_name(word: str, lexicon: Lexicon) -> str:
    """Return a person of the house's name capitalised ("mary gets the red book"), where
    the name is no everyday word too ("will", "rose" stay)."""
    if not _names_a_person(word, lexicon) or word in _NAMES_THAT_ARE_WORDS:
        return word
    return word.capitalize()


# names that are everyday words of a command too ("I will", "may I", "mark it")
_NAMES_THAT_ARE_WORDS = frozenset({
    "will", "may", "can", "rose", "grace", "hope", "joy", "faith", "pat", "bill", "mark",
    "sue", "art", "frank", "jack", "drew", "sky", "summer", "april", "june", "august",
    "bob", "rob", "max", "sunny", "holly", "ivy", "ray", "dawn", "eve", "star",
})


_OWNER_UNMARKED = re.compile(r"\b(?P<name>[A-Za-z]{3,})s(?=\s+[a-z]{2,})")


def _owner_marked(match: re.Match[str], lexicon: Lexicon) -> str:
    name, typed = match.group("name"), match.group(0)
    if lexicon.sense(typed) is not None and not _names_a_person(typed, lexicon):
        return typed  # a word of its own ("books", "glasses")
    return f"{name.capitalize()}'s" if _names_a_person(name, lexicon) else typed


def _capitalised(match: re.Match[str], lexicon: Lexicon) -> str:
    group = next(g for g in ("name", "hname", "kname") if match.group(g))
    name = match.group(group)
    if not _could_be_a_name(name, lexicon):
        return match.group(0)
    offset = match.start(group) - match.start()
    said = match.group(0)
    return said[:offset] + name.capitalize() + said[offset + len(name):]


def _could_be_a_name(word: str, lexicon: Lexicon) -> bool:
    """Return True for a person the house knows ("give jamie a bowl"), or a word it
    does not know that is no plural and no slip of a known word."""
    if lexicon.sense(word) is not None:
        return _names_a_person(word, lexicon)
    if word in _NOT_NAMES or word.endswith("s"):
        return False
    return nearest_word(word, lexicon) is None


def _names_a_person(word: str, lexicon: Lexicon) -> bool:
    """Return True for the name of a person the house knows."""
    sense = lexicon.sense(word)
    return sense is not None and sense.is_entity and sense.top == "human"
