"""Commands typed in a row with nothing between them, and legs of a route with no verb.

"go to the kitchen pick up an apple and give it to me" runs two commands together: the
models read "kitchen pick" as one noun and the apple as a place. A verb of a task right
after the noun that ends a phrase starts a new command, as a comma would say; it is put
in. "go to the bedroom then the guest bedroom then come back" leaves out the "to" of the
second leg, read as the subject of "come"; a route's leg after "then" gets it back.
"""

from __future__ import annotations

import re

# Verbs that open a command, with what may follow them (lookahead): "pick up", "find
# james", "bring it", "give me"; never "a pick", "the find".
_COMMAND_VERBS = (
    r"pick\s+up|grab|find|locate|bring|fetch|get|take|give|hand|put|place|search\s+for|"
    r"look\s+for|meet|go|come|return|deliver|carry"
)
_AFTER_VERB = (
    r"(?=\s+(?:a|an|the|some|my|your|his|her|their|it|them|him|me|us|one|two|three|four|"
    r"five|to|back|up|over|into|(?-i:[A-Z])\w*|[a-z]+(?=\s+(?:to|in|from|on|and)\b|\s*[,.!?]?\s*$))"
    r"\b)"
)
# A word that can end a noun phrase: not a word of a command's frame.
_FRAME_WORDS = frozenset({
    "a", "an", "the", "to", "and", "or", "then", "please", "you", "can", "could", "would",
    "will", "should", "must", "i", "we", "me", "it", "also", "just", "now", "first",
    "but", "so", "if", "when", "once", "after", "before", "pls", "plz", "robot", "mind",
    "want", "need", "like", "let", "lets", "let's", "quickly", "go", "come", "not",
    "don't", "dont", "never", "up", "some", "my", "your", "his", "her", "their", "our",
    "this", "that", "these", "those", "one", "two", "three", "ll", "d", "help", "try",
    "ok", "okay", "hey", "hi", "hello", "u", "ya", "ye",
})
# Verbs whose object does the next verb ("help Mary get", "let James take", "I saw
# Alex put"): one clause, not two commands.
_LETTING_VERBS = frozenset({
    "help", "helps", "let", "lets", "make", "makes", "see", "saw", "seen", "watch",
    "watched", "have", "has", "had", "hear", "heard", "helped", "made", "notice", "noticed",
})
_NOUN_THEN_VERB = re.compile(
    rf"(?<![\w'\u2019])(?P<noun>[A-Za-z]+)\s+(?P<verb>(?:{_COMMAND_VERBS})){_AFTER_VERB}",
    re.IGNORECASE)
# the place a move goes to, then the next leg: "go to the bedroom then the guest room"
_ROUTE_LEG = re.compile(
    r"(?P<leg>\b(?:go|head|walk|move|drive)\s+(?:over\s+)?to\s+(?:the\s+)?[a-z]+(?:\s+[a-z]+)?"
    r"(?:\s*,?\s+then\s+to\s+(?:the\s+)?[a-z]+(?:\s+[a-z]+)?)*)\s*,?\s+then\s+(?=the\s+[a-z]+)",
    re.IGNORECASE)


def with_commands_parted(text: str) -> str:
    """Return ``text`` with a comma where a command runs on into the next ("go to the
    kitchen pick up an apple" -> "go to the kitchen, pick up an apple") and a "to" in
    a route's leg said without one; ``text`` itself where none runs on."""
    parted = _NOUN_THEN_VERB.sub(_parted, with_gaps_filled(text))
    while True:
        routed = _ROUTE_LEG.sub(lambda m: f"{m['leg']} then to ", parted, count=1)
        if routed == parted:
            return parted
        parted = routed


def _parted(match: re.Match[str]) -> str:
    noun = match["noun"]
    if noun.lower() in _FRAME_WORDS or match.start() == 0:
        return match.group(0)
    before = match.string[:match.start()].rstrip()
    if not before or before[-1] in ",;:.!?":
        return match.group(0)  # the noun opens a clause: "James, bring me ..."
    if before.split()[-1].lower() in _LETTING_VERBS:
        return match.group(0)  # "help Mary get the book": what Mary is to do
    return f"{noun}, {match['verb']}"


# "give Alex one water and James two": the verb and the thing said once for two people
_NUMBER = r"(?:a|an|one|two|three|four|five|six|seven|eight|nine|ten|\d+)"
_PERSON = r"(?:me|him|her|them|us|(?-i:[A-Z][a-z]+))"
_GAPPED = re.compile(
    rf"\b(?P<verb>bring|give|get|fetch|hand|pass|take)\s+(?P<first>{_PERSON})\s+"
    rf"(?P<n>{_NUMBER})\s+(?P<thing>[a-z]+(?:\s+[a-z]+)?)\s*,?\s+and\s+(?P<second>{_PERSON})\s+"
    rf"(?P<m>{_NUMBER})(?=\s*(?:[.!?,]|$))", re.IGNORECASE)


def with_gaps_filled(text: str) -> str:
    """Return ``text`` with the verb and thing said again for the second person of
    "give Alex one water and James two" ("... and give James two water")."""
    return _GAPPED.sub(
        lambda m: f"{m['verb']} {m['first']} {m['n']} {m['thing']} and {m['verb']} "
                  f"{m['second']} {m['m']} {m['thing']}", text)
