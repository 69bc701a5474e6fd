"""Nouns left out of a command, put back: "bring me one too", "give two to Mary", "the red one".

"one" standing for a noun and a number with no noun after it ("two of them", "give
two to Mary and one to me") mean the kind of thing mentioned last. The parser reads
them as numbers, so the noun is put back into the words before they are read, as the
person would have said it in full ("give two apples to Mary and one apple to me").
"""

from __future__ import annotations

import re

from chatbot.nlu.coref import Discourse
from kb.lexicon import Lexicon, colour_of, number_value, plural_of, size_of

_TOKEN = re.compile(r"[A-Za-z0-9']+|[^\sA-Za-z0-9']")
_NOT_COUNTED = frozenset({"a", "an", "and"})
"""Words number_value reads that are no count of their own."""


def with_nouns_restored(text: str, discourse: Discourse, lexicon: Lexicon) -> str:
    """Return the command with the last thing's noun after a bare "one" or number;
    the text unchanged when it has none or nothing was mentioned before."""
    kind = _last_kind(discourse)
    if kind is None:
        return text
    noun = kind.replace("_", " ")
    tokens = _TOKEN.findall(text)
    out: list[str] = []
    index = 0
    while index < len(tokens):
        token = tokens[index]
        lower = token.lower()
        after = tokens[index + 1].lower() if index + 1 < len(tokens) else ""
        counted = number_value([lower]) if lower not in _NOT_COUNTED else None
        if lower in ("one", "ones") and not _noun_follows(tokens, index + 1, lexicon):
            before = out[-1].lower() if out else ""
            named = noun if lower == "one" else _plural(noun)
            if lower == "one" and not _determines(before):
                named = f"{'an' if noun[0] in 'aeiou' else 'a'} {noun}"  # "bring me one"
            out.append(named)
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


_DETERMINERS = frozenset({"the", "a", "an", "this", "that", "other", "another", "each",
                          "every", "any", "some", "my", "your", "his", "her", "their", "our"})


def _determines(word: str) -> bool:
    """Return True if ``word`` may come right before a noun: "the", "other", "red"."""
    return word in _DETERMINERS or colour_of(word) is not None or size_of(word) is not None


def _last_kind(discourse: Discourse) -> str | None:
    """Return the kind of the thing mentioned last ("cup"), None if no thing was."""
    for mention in reversed(discourse.mentions):
        if mention.top == "object" and mention.name is not None:
            return mention.name
    return None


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
                             "here", "there", "now", "each", "is", "are", "by", "near", "but"})


def _is_unknown_noun(word: str) -> bool:
    """A word that is neither a known noun nor a function word may be a noun we do not
    know ("two towels"): it is left for the reader to name back."""
    return word.isalpha() and word not in _FUNCTION_WORDS


def _them_at(tokens: list[str], index: int) -> bool:
    return index < len(tokens) and tokens[index].lower() in ("them", "those", "these")


def _plural(noun: str) -> str:
    *rest, last = noun.split()
    return " ".join([*rest, plural_of(last)])
