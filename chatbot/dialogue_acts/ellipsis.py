"""Words left out of a command, put back: "bring me one too", "give two to Mary", "the red
one"; "and my own cup too" is the task's verb and recipient with a new thing.

"one" standing for a noun and a number with no noun after it ("two of them", "give
two to Mary and one to me") mean the kind of thing mentioned last. The parser reads
them as numbers, so the noun is put back into the words before they are read, as the
person would have said it in full ("give two apples to Mary and one apple to me").
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence

from chatbot.nlu import answers
from chatbot.nlu.checks import go_on_lead
from chatbot.nlu.coref import Discourse
from chatbot.nlu.gapping import HANDING_VERBS
from chatbot.nlu.mentions import Mention
from kb.frames import SPEAKER, Action, Frame
from kb.lexicon import Lexicon, colour_of, number_value, plural_of, size_of, verb_action

_TOKEN = re.compile(r"[A-Za-z0-9']+|[^\sA-Za-z0-9']")
_NOT_COUNTED = frozenset({"a", "an", "and"})
"""Words number_value reads that are no count of their own."""


def with_nouns_restored(
    text: str, discourse: Discourse, lexicon: Lexicon, kinds: Mapping[str, str] | None = None
) -> str:
    """Return the command with the last thing's noun after a bare "one" or number;
    the text unchanged when it has none or nothing was mentioned before. ``kinds``: the
    kind of each known thing, for a thing mentioned by its id ("book1": a book)."""
    text = _AFTERTHOUGHT.sub(r"\g<article> \g<quality> \g<noun>\g<adding>", text)
    count = _last_count(discourse)
    if count is not None:  # "and the same number of cups": as many as the thing before
        text = _SAME_NUMBER.sub(f"{count} ", text)
    kind = last_kind(discourse)
    if kind is not None and kinds is not None:
        kind = kinds.get(kind, kind)
    if kind is None:
        # nothing before the line: "one" may still stand for a noun said earlier in it
        # ("move the red book to the desk and the blue one to the nightstand")
        return _in_line_nouns_restored(text, lexicon)
    said_before = kind.replace("_", " ")
    tokens = _TOKEN.findall(text)
    out: list[str] = []
    index = 0
    while index < len(tokens):
        token = tokens[index]
        lower = token.lower()
        sense = lexicon.sense(lower) if lower not in ("one", "ones") else None
        if sense is not None and sense.top == "object" and not sense.is_entity:
            said_before = sense.name.replace("_", " ")  # "a cup as well, a small one"
        noun = said_before
        after = tokens[index + 1].lower() if index + 1 < len(tokens) else ""
        counted = number_value([lower]) if lower not in _NOT_COUNTED else None
        if lower in ("one", "ones") and not _noun_follows(tokens, index + 1, lexicon):
            before = out[-1].lower() if out else ""
            named = noun if lower == "one" else _plural(noun)
            handed_to_her = before == "her" and len(out) > 1 and out[-2].lower() in HANDING_VERBS
            if lower == "one" and (not _determines(before) or handed_to_her):
                # "bring me one"; "take her one as well": one for her, not hers
                named = f"{'an' if noun[0] in 'aeiou' else 'a'} {noun}"  # "bring me one"
            out.append(named)
        elif lower in _OWN and _after_a_verb(tokens, index, lexicon):
            out.append(f"{_OWN[lower]} {noun}")  # "take his to him": his book
        elif counted is not None and counted > 1 and after == "of" and _them_at(tokens, index + 2):
            out.append(f"{token} {_plural(noun)}")  # "two of them"
            index += 3
            continue
        elif counted is not None and counted > 1 and not _noun_follows(tokens, index + 1, lexicon):
            out.append(f"{token} {_plural(noun)}")
        else:
            out.append(token)
        index += 1
    restored = " ".join(out)
    return re.sub(r"\s+([,.;!?])", r"\1", restored)


def _in_line_nouns_restored(text: str, lexicon: Lexicon) -> str:
    """Return the text with each "the blue one" / "the other one" after a thing's noun
    said as that noun ("the blue book"); the text itself where no noun comes before."""
    tokens = _TOKEN.findall(text)
    out: list[str] = []
    noun: str | None = None
    for index, token in enumerate(tokens):
        lower = token.lower()
        sense = lexicon.sense(lower) if lower not in ("one", "ones") else None
        if sense is not None and sense.top == "object" and not sense.is_entity:
            noun = sense.name.replace("_", " ")
        before = out[-1].lower() if out else ""
        if (lower in ("one", "ones") and noun is not None and before != "each"
                and _determines(before) and not _noun_follows(tokens, index + 1, lexicon)):
            out.append(noun if lower == "one" else _plural(noun))
        else:
            out.append(token)
    if out == tokens:
        return text
    return re.sub(r"\s+([,.;!?])", r"\1", " ".join(out))


# "bring her a cup as well, a small one": the one said after is that cup, described
_AFTERTHOUGHT = re.compile(
    r"\b(?P<article>a|an|the)\s+(?P<noun>[a-z]+)(?P<adding>\s+(?:too|as\s+well|also))?\s*,\s*"
    r"(?:a|an|the)\s+(?P<quality>[a-z]+)\s+one\b",
    re.IGNORECASE,
)

_OWN = {"mine": "my", "yours": "your", "his": "his", "hers": "her", "theirs": "their",
        "ours": "our"}
"""A possessive said for a thing after its verb ("put mine on the desk") and the word it
stands before the thing's noun with."""

_DETERMINERS = frozenset({"the", "a", "an", "this", "that", "other", "another", "each",
                          "every", "any", "some", "my", "your", "his", "her", "their", "our"})


def _determines(word: str) -> bool:
    """Return True if ``word`` may come right before a noun: "the", "other", "red"."""
    return word in _DETERMINERS or colour_of(word) is not None or size_of(word) is not None


_SAME_NUMBER = re.compile(
    r"\b(?:the\s+same\s+(?:number|amount)\s+of|as\s+many)\s+", re.IGNORECASE)


def _last_count(discourse: Discourse) -> int | None:
    """Return how many of the thing mentioned last were asked for, None if not said."""
    last = _last_thing(discourse)
    return last.number if last is not None else None


def last_kind(discourse: Discourse) -> str | None:
    """Return the kind of the thing mentioned last ("cup"), None if no thing was."""
    last = _last_thing(discourse)
    return last.name if last is not None else None


def _last_thing(discourse: Discourse) -> Mention | None:
    """Return the mention of the thing spoken of last, None if no thing was."""
    return next((m for m in reversed(discourse.mentions)
                 if m.top == "object" and m.name is not None), None)


def _noun_follows(tokens: list[str], index: int, lexicon: Lexicon) -> bool:
    """Return True if a noun (after adjectives) comes next: "one apple", "two red cups"."""
    while index < len(tokens):
        word = tokens[index].lower()
        if colour_of(word) or size_of(word):
            index += 1
            continue
        return word == "of" or lexicon.sense(word) is not None or _is_unknown_noun(word)
    return False


_FUNCTION_WORDS = frozenset({"to", "for", "on", "in", "into", "onto", "at", "from", "and", "or",
                             "too", "also", "as", "please", "pls", "plz", "then", "more", "with",
                             "here", "there", "now", "each", "is", "are", "by", "near", "but",
                             # a clause after "one" ("the red one since you're there",
                             # "one if you can"): no noun of the one
                             "since", "because", "cos", "if", "so", "while", "when", "before",
                             "after", "though", "that", "which", "who", "you", "i", "we", "he",
                             "she", "it", "they", "thanks", "thank", "will", "would", "should",
                             "could", "can", "maybe", "perhaps", "instead", "again", "first",
                             "later", "only", "just", "either", "not"})


def _is_unknown_noun(word: str) -> bool:
    """A word that is neither a known noun nor a function word may be a noun we do not
    know ("two towels"): it is left for the reader to name back."""
    return word.isalpha() and word not in _FUNCTION_WORDS


def _them_at(tokens: list[str], index: int) -> bool:
    return index < len(tokens) and tokens[index].lower() in ("them", "those", "these")


def _plural(noun: str) -> str:
    *rest, last = noun.split()
    return " ".join([*rest, plural_of(last)])


_SAID_WITH = {Action.BRING: "bring", Action.GIVE: "give", Action.GET: "get", Action.PUT: "put"}
_FOR_SOMEONE = frozenset({"for", "to"})
_PERSON_WORDS = frozenset({"me", "him", "her", "them", "us", "myself"})


def with_task_verb(text: str, task: Sequence[Frame], lexicon: Lexicon) -> str | None:
    """Return a verbless addition to the task said with the task's verb and recipient
    ("and my own cup too" after "bring me Alex's cup": "and bring me my own cup too";
    "and a cushion for her as well": "and bring a cushion for her as well"), so the
    understander reads its owners and new kinds as a command; None when the line has a
    verb, or the task has no thing to bring or put."""
    words = answers.words_of(text)
    if not words or any(verb_action(w) is not None for w in words):
        return None
    last = next((f for f in reversed(task) if f.action in _SAID_WITH and f.object), None)
    if last is None:
        return None
    lead = go_on_lead(text)
    core = " ".join(_plain(words[len(lead) + _skipped(words, lead):]))
    if not core:
        return None
    verb = _SAID_WITH[last.action]
    said = f"{verb} {core}"
    if not _for_someone(words, lexicon) and last.goal is not None:
        whom = _goal_words(last.goal, lexicon)
        if whom is None:
            return None
        said = f"{verb} {whom} {core}" if _is_person(last.goal, lexicon) else f"{said} {whom}"
    return f"{' '.join(lead)} {said}".strip()


_ADDING_ENDS = (("too",), ("as", "well"), ("also",))
_POSSESSIVES = frozenset({"my", "your", "his", "her", "their", "our", "'s"})


def _plain(words: Sequence[str]) -> list[str]:
    """Return the words without what the addition already said ("too", "as well") and
    without "own" after an owner ("my own cup" is my cup)."""
    out = list(words)
    for end in _ADDING_ENDS:
        if tuple(out[-len(end):]) == end and len(out) > len(end):
            out = out[: -len(end)]
    return [w for i, w in enumerate(out) if not (w == "own" and i and out[i - 1] in _POSSESSIVES)]


def _skipped(words: Sequence[str], lead: tuple[str, ...]) -> int:
    """Return how many words ("oh", "ok") come before the lead."""
    if not lead:
        return 0
    for start in range(len(words)):
        if tuple(words[start:start + len(lead)]) == lead:
            return start
    return 0


def _for_someone(words: Sequence[str], lexicon: Lexicon) -> bool:
    """Return True when the words say whom the thing is for ("for her", "to Mary")."""
    return any(
        before in _FOR_SOMEONE and (word in _PERSON_WORDS or lexicon.top_of(word) == "human")
        for before, word in zip(words, words[1:], strict=False)
    )


def _is_person(name: str, lexicon: Lexicon) -> bool:
    return name == SPEAKER or lexicon.top_of(name) == "human"


def _goal_words(name: str, lexicon: Lexicon) -> str | None:
    """Return the words for where a thing goes: "me", "mary", "on the dining table"."""
    if name == SPEAKER:
        return "me"
    top = lexicon.top_of(name)
    words = name.replace("_", " ")
    if top == "human":
        return words
    if top == "furniture":
        return f"on the {words}"
    if top == "room":
        return f"to the {words}"
    return None


def _after_a_verb(tokens: list[str], index: int, lexicon: Lexicon) -> bool:
    """Return True for a word right after a verb ("take his to him"), or after a verb
    and the person it is for ("take Alex his")."""
    if index > 0 and verb_action(tokens[index - 1].lower()) is not None:
        return True
    if index < 2 or verb_action(tokens[index - 2].lower()) is None:
        return False
    sense = lexicon.sense(tokens[index - 1].lower())
    return sense is not None and sense.is_entity and sense.top == "human"

