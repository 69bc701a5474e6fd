"""Set phrases the parser was never shown, put in words it reads well before parsing.

The shipped models learnt from EWT and generated commands, where "something" is rare:
"bring me something to drink" came out with "something" as a verb. Each idiom here
says the same thing in a phrase the models parse right ("bring me a drink").
"""

from __future__ import annotations

import re

from kb.lexicon_words import VERBS

_IDIOMS = (
    (re.compile(r"\b(?:some|any)thing\s+to\s+drink\b", re.IGNORECASE), "a drink"),
    (re.compile(r"\b(?:some|any)thing\s+to\s+eat\b", re.IGNORECASE), "some food"),
    # meeting a person in words the models were never shown (RoboCup@Home GPSR's "meet",
    # "join"): "meet", which they read as a verb before a name, says the same
    (re.compile(r"\bkeep\s+((?:\w+\s+)?\w+)\s+company\b", re.IGNORECASE), r"meet \1"),
    (re.compile(r"\b(?:track|hunt)\s+down\b", re.IGNORECASE), "find"),
    (re.compile(r"\b(?:track|hunt)\s+(\w+)\s+down\b", re.IGNORECASE), r"find \1"),
    (re.compile(r"\bjoin\b", re.IGNORECASE), "meet"),
    # moving in words the models read as other verbs ("make your way to the kitchen")
    (re.compile(r"\bmake\s+(?:your|its)\s+way\b", re.IGNORECASE), "go"),
    # a courtesy word closing a sentence is read as the noun before it ("the remote plz"
    # with "remote" a compound of "plz"); after a comma it is read apart
    (re.compile(r"(?<=\w)\s+(please|pls|plz|thanks|thx|ty|cheers|thank you)(?=\s*(?:[.!?]|$))",
                re.IGNORECASE), r", \1"),
    (re.compile(r"\bgimme\b", re.IGNORECASE), "give me"),
    # order in words the models read as a noun phrase ("after that give Mary a coke" made
    # "give" a noun): "then" says the same (chatbot/nlu/sequence.py)
    (re.compile(r"\bafter\s+(?:that|this)\b", re.IGNORECASE), "then"),
    (re.compile(r"\b(?:once|when)\s+(?:you(?:'re|\s+are)\s+(?:done|finished)"
                r"|you(?:'ve|\s+have)\s+(?:done|finished)\s+(?:that|this|it)"
                r"|(?:that|this|it)(?:'s|\s+is)\s+(?:done|finished))(?:\s+with\s+(?:that|this|it))?",
                re.IGNORECASE), "then"),
    # "a beer n a cup": chat shorthand for "and"
    (re.compile(r"(?<=\s)n(?=\s)"), "and"),
    # the tokenizer leaves "pepsi;" one word in "an orange; a pepsi; a bowl"
    (re.compile(r"(?<=\w);"), " ;"),
)


# A capitalised verb that opens a sentence before a name ("Approach Mary", "Visit Alex")
# is read with the name as one proper noun; in lower case the models read the verb.
_VERB_BEFORE_NAME = re.compile(r"(?:^|(?<=[.!?]\s))([A-Z][a-z]+)(?=\s+[A-Z][a-z])")


def in_plain_words(text: str) -> str:
    """Return ``text`` with each idiom in its plain phrasing."""
    for pattern, plain in _IDIOMS:
        text = pattern.sub(plain, text)
    return _VERB_BEFORE_NAME.sub(_lower_verb, text)


def _lower_verb(match: re.Match[str]) -> str:
    word = match.group(1)
    return word.lower() if word.lower() in VERBS else word
