"""Asides: what people say around a command that is said to nobody in particular.

People give reasons, comments and complaints beside what they ask: "find the keys, I've
lost them again", "fetch four cups for the dining table, we've got guests", "could you
bring it to me? I want to wash it", "scratch the red one, it's too heavy". Read as part
of the command, the aside's verb is a task the robot lacks ("I can't lose") or its
words go unread, and the whole request is refused.

An aside is a piece of the line (a sentence, or the part after a comma, a dash or a
"because") that opens with someone other than the robot as its subject ("I", "we",
"it", "his battery", "Mary") or with a reason ("because", "since", "as"). The
understander drops asides only where the line as said was not understood, and only
keeps the result where the rest is: a line understood as said never loses a word.
"""

from __future__ import annotations

import re

from chatbot.nlu.coref import Discourse
from chatbot.nlu.mentions import MentionKind
from kb.lexicon import phrase_of, plural_of, verb_action

# a piece begins after the end of a sentence, a comma, a semicolon or a dash
_PIECE_BREAK = re.compile(
    r"(?<=[.!?])\s+|\s*[,;]\s*|\s+[-\u2013\u2014]+\s+"
    r"|(?<!anything)(?<!something)(?<!everything)(?<!nothing)(?<!all)"  # "anything but a coke"
    r"\s+(?=(?:but|because|cos|coz|cause|since|so)\s)"
    # a wish said after a comment with no comma: "my hands are sticky i need a towel"
    r"|\s+(?=(?:i|we)\s+(?:need|want|would\s+like|'d\s+like)\s)"
    # where the speaker is, said inside the command: "fetch me the remote im on the sofa"
    r"|\s+(?=(?:i'm|im|i\s+am)\s+(?:on|in|at|by|near|sitting|standing|lying|up|down)\b)",
    re.IGNORECASE)

_REASON_LEADS = ("because", "cause", "'cause", "cos", "coz", "since", "as", "if", "sorry",
                 "apologies")
_JOINERS = ("and", "but", "so", "though", "although", "coz")
_INTERJECTIONS = ("no", "wait", "oh", "oops", "hmm", "erm", "um", "ah", "well", "...")
_PERSONAL_SUBJECTS = frozenset({
    "i", "i'm", "im", "i've", "ive", "i'd", "i'll", "we", "we're", "we've", "we'd",
    "he", "he's", "he'd", "she", "she's", "she'd", "it", "it's", "its", "they",
    "they're", "they've", "that's", "there's", "this", "that",
})
_POSSESSIVES = frozenset({"my", "his", "her", "our", "their", "your"})
# a subject said with its verb ("his battery's dead", "the tea is cold", "Mary says")
_SAYS = re.compile(
    r"^(?:\w+'s|\w+\s+(?:is|are|was|were|has|have|had|looks?|seems?|says?|said|thinks?|"
    r"wants?|needs?|keeps?)\b)", re.IGNORECASE)
# a request in the first person is a command, not an aside: "I'd like a coke", "I need
# you to find Mary", "can I get an apple"
_REQUEST = re.compile(
    r"^(?:\w+'?d\s+(?:like|love)|\w+\s+would\s+(?:like|love)|\w+\s+(?:could\s+use|"
    r"(?:wants?|needs?)\s+(?:a|an|some|the|my|his|her|their|one|two|three|you\s+to))\b|"
    r"(?:can|could|may)\s+i\b|i'?ll\s+(?:have|take))",
    re.IGNORECASE)


def without_asides(text: str) -> str | None:
    """Return the text without its asides, None where it has none (or is all asides)."""
    apart = asides_apart(text)
    return apart[0] if apart is not None else None


def asides_apart(text: str) -> tuple[str, tuple[str, ...]] | None:
    """Return the text without its asides and the asides; None where it has none (or is
    all asides)."""
    pieces = [p for p in _PIECE_BREAK.split(text.strip()) if p]
    kept = [p for p in pieces if not is_aside(p)]
    if len(kept) == len(pieces) or not kept:
        return None
    asides = tuple(p for p in pieces if p not in kept)
    return ", ".join(p.rstrip(".!?") for p in kept), asides


# a question put to the robot before what it is asked to do: "do you know where the
# remote is? bring it", "any cokes in the fridge? bring me one", "are you busy?"
_QUESTION_OPENERS = frozenset({
    "do", "does", "did", "have", "has", "had", "are", "is", "was", "were", "can", "could",
    "would", "will", "any", "where", "what", "who", "whose", "which", "how", "when", "why",
    "got", "know", "seen", "anything", "anyone",
})
_WH_QUESTION = re.compile(
    r"^(?:where|what|who|whose|which|how|when|why)\s+(?:is|are|was|were|did|does|do|has|have|"
    r"had|'s)\b")


def _asks_the_robot(words: list[str], ends_with_question_mark: bool) -> bool:
    """Return True for a question put to the robot that asks for no task ("can you
    reach the counter?", "have you got a free hand?"; "can you bring me a coke?" is a
    request, read as one)."""
    if not words or words[0] not in _QUESTION_OPENERS:
        return False
    if not ends_with_question_mark and not _WH_QUESTION.match(" ".join(words)):
        return False
    if words[1:2] in (["i"], ["we"]):
        return False  # "could I trouble you for a water?", "can I have ...": a request
    if words[1:2] == ["you"]:  # the verb said of the robot: "can you *bring* ...", "have you *got*"
        after = [w for w in words[2:] if w not in _ADVERBS]
        verbs = after[:1]
    else:
        verbs = words[1:]
    return not any(verb_action(w) is not None and w not in _NO_TASK_VERBS for w in verbs)


_ADVERBS = frozenset({"please", "pls", "just", "quickly", "maybe", "possibly", "also",
                      "still", "now", "kindly"})
_NO_TASK_VERBS = frozenset({"have", "got", "seen", "see", "know", "is", "are", "be", "go",
                            "went", "gone", "put", "left", "keep", "kept", "leave", "reach"})
"""Verbs of a question that ask about the house, not for a task: "have you seen my
glasses?", "where did the scissors go?", "where did I put my keys?"."""


# where someone or something is, said beside the command, is a hint to keep ("find James,
# he might be in the kitchen")
_WHERE = re.compile(
    r"\b(?:is|are|'s|'re|be|was|were|sits?|lies?|left)\b.*\b(?:in|on|at|by|near|under|"
    r"behind|beside|upstairs|downstairs)\b")


_RUN_OUT = re.compile(r"\b(?:out\s+of|run\s+out|ran\s+out|no\s+more|none\s+left)\b")


# the choice left to the robot: "any of them is fine", "either will do", "whichever"
_CHOICE_LEFT_OPEN = re.compile(
    r"^(?:any|either|whichever|whatever|both)\b.*\b(?:fine|ok|okay|do|works?|matters?|good)$")


def is_aside(piece: str) -> bool:
    """Return True for a piece said about someone or something, not to the robot."""
    words = piece.lower().rstrip(".!?").split()
    while words and (words[0] in _JOINERS or words[0] in _INTERJECTIONS):
        words = words[1:]
    if not words:
        return len(piece.split()) > 0  # "no wait": words of no task at all
    while len(words) > 1 and words[0] in _TIMES:
        words = words[1:]  # "tonight we have guests": the time says nothing of the task
    said = " ".join(words)
    if _asks_the_robot(words, piece.rstrip().endswith("?")):
        return True
    if said.startswith(_NOT_NEEDED) or words[0] == "not" and not any(
        verb_action(w) is not None for w in words
    ):
        return True  # "no need to come back", "not the sofa": what not to do
    if _REQUEST.match(said) or _WHERE.search(said) and not _RUN_OUT.search(said):
        return False  # ("we're out of cups on the table" says what is missing, not where)
    if words[0] in _REASON_LEADS or _CHOICE_LEFT_OPEN.match(said):
        return True
    if words[0] in _PERSONAL_SUBJECTS:
        return len(words) > 1
    if words[0] in _POSSESSIVES and len(words) > 2:
        return bool(_SAYS.match(" ".join(words[1:])))
    # "people are coming round", "James has a meeting", "the baby's crying": someone said
    # with their verb
    while len(words) > 2 and words[0] in _DETERMINERS:
        words = words[1:]
    said = " ".join(words)
    if len(words) == 2 and words[0].endswith("'s"):
        # "baby's crying" says what someone does; "Alex's cup" names a thing
        return words[1].endswith(("ing", "ed")) or words[1] in _STATES
    return len(words) > 2 and verb_action(words[0]) is None and bool(_SAYS.match(said))


_STATES = frozenset({"gone", "out", "away", "asleep", "awake", "ill", "sick", "tired", "hungry",
                     "thirsty", "back", "home", "late", "here", "busy", "cold", "hot", "upset"})


_DETERMINERS = frozenset({"the", "a", "an", "this", "that", "these", "those", "our", "your"})


_TIMES = frozenset({"tonight", "today", "tomorrow", "later", "soon", "now", "yesterday",
                    "earlier", "anyway", "well", "oh", "also"})
_NOT_NEEDED = ("no need", "don't bother", "dont bother", "you don't need to",
               "you dont need to", "don't worry about", "dont worry about")


# a number said alone where a noun would follow: "put two there", "grab two"
_BARE_COUNT = re.compile(
    r"\b(two|three|four|five|six|seven|eight|nine|ten|\d+)\b(?=\s*(?:[,.!?]|$)|\s+(?:there|here|"
    r"to|for|on|onto|in|into|please|pls|of\s+them)\b)", re.IGNORECASE)


def with_count_named(text: str, discourse: Discourse) -> str:
    """Return the rest of a line with a bare number given the noun of the thing its
    aside named last ("we're out of cups on the dining table, put two there": two cups);
    the text itself where no thing was named."""
    kind = next((m.name for m in reversed(discourse.mentions)
                 if m.top == "object" and m.name and m.kind is MentionKind.TYPE), None)
    if kind is None:
        return text
    noun = plural_of(phrase_of(kind))
    return _BARE_COUNT.sub(lambda m: f"{m.group(1)} {noun}", text)
