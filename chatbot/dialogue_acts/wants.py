"""Wants and needs: "Mary needs a coke", "I could do with a drink", "my throat is dry".

A want or need said in other words than the understander reads is put in its words:
"I could do with a drink" -> "I want a drink", "a drink would be nice" -> "I want a
drink", "my throat is dry" -> "I'm thirsty" (kb.lexicon_words.NEED_WORDS).
"""

from __future__ import annotations

import re

from chatbot.dialogue_acts.remark_words import NEEDS_SAID_OTHERWISE, WANTING, WELCOME
from chatbot.nlu.answers import known_phrases
from kb.lexicon import Lexicon, verb_action
from kb.lexicon_words import NEED_WORDS, NOT_THINGS

NEGATIONS = frozenset({"not", "never", "don't", "dont", "doesn't", "doesnt", "didn't",
                        "didnt", "no", "won't", "wont", "can't", "cant", "'m not"})
_READ_AS_WANTS = frozenset({"want", "wants", "need", "needs", "like", "love", "prefer", "have"})
"""Verbs of wanting the understander reads itself (chatbot.nlu.clauses.REQUEST_VERBS)."""


def is_need(words: list[str]) -> bool:
    """ "I'm starving", "we're so thirsty": a need of the speaker's."""
    if words[0] not in ("i", "we") or NEGATIONS & set(words):
        return False
    return any(w in NEED_WORDS for w in words)


def wants(words: list[str], lexicon: Lexicon) -> bool:
    """ "Mary needs a coke", "I'd like an apple", "I want you to go": a thing or an act
    asked for; "I don't want anything" and "I need to think" ask for none."""
    words = plainly(words)
    at = wanting_at(words)
    if at is None:
        return False
    start, end = at
    if NEGATIONS & set(words[:start]):
        return False
    if words[end:end + 1] == ["to"]:  # "I need to sleep": the speaker's own act
        verb = words[end + 1] if end + 1 < len(words) else ""
        return verb_action(verb) is not None
    if end >= len(words):
        return False
    if [w for w in words[:start] if w not in _NOT_SUBJECT] in ([], ["i"], ["we"]):
        return True  # the speaker's want: the understander learns a kind it lacks
    return _wanted(words, start, end, lexicon) is not None


_TASK_NOUNS = frozenset({"thing", "things", "job", "jobs", "favour", "favor", "favours",
                         "favors", "errand", "errands", "task", "tasks", "chores", "stuff"})
_TASKS_ENDS = ((), ("done",), ("doing",), ("for", "you"), ("to", "do"), ("from", "you"),
               ("you", "can", "do"), ("done", "please"), ("done", "today"))


def announces_tasks(words: list[str]) -> bool:
    """ "I need two things done", "I've got a few jobs for you": tasks said to come,
    no thing asked for (the commands follow, "first, ...")."""
    words = plainly(words)
    at = wanting_at(words)
    if at is None:
        for index, word in enumerate(words[:4]):
            if word in ("have", "'ve", "got"):
                at = (index, index + 1 + (words[index + 1 : index + 2] == ["got"]))
                break
    if at is None:
        return False
    rest = words[at[1]:]
    while rest and (rest[0] in _COUNTING or rest[0] in ("a", "some", "few", "couple", "of")):
        rest = rest[1:]
    return bool(rest) and rest[0] in _TASK_NOUNS and tuple(rest[1:]) in _TASKS_ENDS


_COUNTING = frozenset({"two", "three", "four", "five", "2", "3", "4", "5", "several", "many"})


_INTENSIFIERS = frozenset({"really", "just", "so", "totally", "absolutely", "kinda", "actually",
                           "definitely", "seriously", "truly", "badly"})
"""Words said inside a want that change nothing of it ("I could *really* go for a beer")."""


def plainly(words: list[str]) -> list[str]:
    """Return the words without the intensifiers a want may have inside it."""
    return [w for w in words if w not in _INTENSIFIERS]


def wanting_at(words: list[str]) -> tuple[int, int] | None:
    for index in range(len(words)):
        for phrase in WANTING:
            if tuple(words[index:index + len(phrase)]) == phrase:
                return index, index + len(phrase)
    return None


def request_of(words: list[str], lexicon: Lexicon) -> str | None:
    """Return a want or need said in other words in the understander's words, or None.

    "I could do with a drink" -> "I want a drink"; "a drink would be nice" -> "I want a
    drink"; "Mary needs a coke" -> "give mary a coke"; "my throat is dry" -> "I'm
    thirsty"; "I'm feeling peckish" -> "I'm peckish".
    """
    words = plainly(words)
    if not words:
        return None
    for need, cue in NEEDS_SAID_OTHERWISE:
        if all(w in words for w in cue):
            return f"I'm {need}"
    at = wanting_at(words)
    if at is not None:
        return _wanted(words, *at, lexicon)
    if NEGATIONS & set(words):
        return None
    if words[0] in ("i", "we") and any(w in NEED_WORDS for w in words):
        need = next(w for w in words if w in NEED_WORDS)
        return f"I'm {need}"  # "I'm feeling a bit peckish"
    if words[0] not in ("a", "an", "some", "something", "anything"):
        return None
    for index in range(1, len(words) - 2):
        said = words[index:index + 3]
        if said[0] in ("would", "'d") and said[1] == "be" and said[2] in WELCOME:
            return "I want " + " ".join(_spoken(words[:index]))
    return None


_OBJECT_FORMS = {"she": "her", "he": "him", "they": "them", "i": "me", "we": "us"}
_NOT_SUBJECT = frozenset({"would", "'d", "will", "'ll", "also", "too", "probably", "could"})


def _wanted(words: list[str], start: int, end: int, lexicon: Lexicon) -> str | None:
    """ "I could murder a beer" -> "I want a beer"; "Mary needs a coke" -> "give mary a
    coke": the wish of another is a thing to give them."""
    if NEGATIONS & set(words[:start]) or end >= len(words) or words[end] in ("to", "you"):
        return None
    subject = [w for w in words[:start] if w not in _NOT_SUBJECT]
    thing = " ".join(_spoken(words[end:]))
    if subject in ([], ["i"], ["we"]):
        if subject and words[end - 1] in _READ_AS_WANTS:
            return None  # "I'd like a coke" is read as it is said
        return f"I want {thing}"
    things = known_phrases(thing, lexicon)
    if len(subject) > 4 or not (
        any(p.sense.top == "object" for p in things) or _new_thing(words[end:], lexicon)
    ):
        return None  # "she wants a word with you": nothing to give her
    whom = " ".join(_OBJECT_FORMS.get(w, w) for w in _spoken(subject))
    return f"give {whom} {thing}"


_ARTICLES = frozenset({"a", "an", "some", "another", "his", "her", "their", "my", "your"})


def _new_thing(words: list[str], lexicon: Lexicon) -> bool:
    """Return True for "a cushion", "some pizza": one plain noun the robot has no word
    for, after an article at most; a thing to give, its kind learnt as the speaker's
    wants are. "a word with you", "a break", "something" name nothing to carry."""
    said = [w for w in words if w not in ("please", "now", "too", "also")]
    if said[:1] and said[0] in _ARTICLES:
        said = said[1:]
    if len(said) != 1:
        return False
    noun = said[0]
    return (_NEW_NOUN.fullmatch(noun) is not None and noun not in NOT_THINGS
            and noun not in _NOT_NOUNS and lexicon.sense(noun) is None
            and verb_action(noun) is None)


_NEW_NOUN = re.compile(r"[a-z]{3,24}")
_NOT_NOUNS = frozenset({"something", "anything", "nothing", "everything", "one", "ones",
                        "more", "some", "that", "this", "those", "these", "them", "it",
                        "her", "him", "you", "me", "us", "lots", "plenty", "all"})


def _spoken(words: list[str]) -> list[str]:
    """Return words with their cut contractions put back ("mary 's" -> "mary's")."""
    out: list[str] = []
    for word in words:
        if word.startswith("'") and out:
            out[-1] += word
        else:
            out.append(word)
    return out
