"""Turns said in words the dialogue acts do not read, put in words they do.

- "Oops, I said Alex but I meant James" / "I meant James": "no, not Alex, James".
- "actually yes, do it after all" / "do it anyway": "carry on" (the cancelled task).
- "Add two more (apples)": "N more" is read by the fragments as a count to add to.
- "the blue one if you can", "..., one at a time": a softener asks nothing more (the
  parser's own list of them, chatbot/nlu/idioms.py, read off every turn: an answer or a
  fragment never reaches the parser).
- "The apple should be a green one" / "it should be the red one": "the green one".
- "then at least fetch me a bowl": "then fetch me a bowl" (not before a count).
- "my phone's gone missing", "I've lost my keys": "please find my phone".
- "he likes the small ones": "make his the small one".
- "... while you're at it": "... too".
"""

from __future__ import annotations

import re

from chatbot.nlu.gapping import with_verbs_said_again
from chatbot.nlu.idioms import without_softening

_REPHRASINGS = (
    (re.compile(r"^(?:(?:oops|sorry|no|oh|ah)[\s,]+)*i\s+said\s+(?P<said>[\w ]+?)\s*,?\s*"
                r"(?:but\s+)?i\s+meant\s+(?P<meant>[\w ]+?)\s*[.!]?$", re.IGNORECASE),
     r"no, not \g<said>, \g<meant>"),
    (re.compile(r"^(?:(?:oops|sorry|no|oh|ah)[\s,]+)*i\s+meant\s+(?P<meant>[\w ]+?)\s*[.!]?$",
                re.IGNORECASE),
     r"no, \g<meant>"),
    (re.compile(r"^(?:(?:actually|oh|ok|okay|yes|yeah|well|no)[\s,]+)*(?:please\s+)?"
                r"(?:do|bring|get|fetch)\s+(?:it|that|them)\s+(?:after\s+all|anyway|anyways)"
                r"(?:\s+please)?\s*[.!]?$", re.IGNORECASE),
     "carry on"),
    (re.compile(r"^(?:(?:no|actually|sorry|oh)[\s,]+)*(?:the\s+(?P<kind>[a-z]+)|it|that)\s+"
                r"(?:should|must|has\s+to|needs\s+to)\s+be\s+(?:a|an|the)\s+(?P<quality>[a-z]+)"
                r"(?:\s+one)?\s*[.!]?$", re.IGNORECASE),
     r"the \g<quality> one"),
    # "(then) at least fetch me a bowl": what is asked for, said as the lesser wish;
    # before a count ("at least two apples") it is a count and stays
    (re.compile(r"\bat\s+least\s+(?!(?:\d+|one|two|three|four|five|six|seven|eight|nine|"
                r"ten|a|an|the|some|half|a\s+few)\b)", re.IGNORECASE),
     ""),
    # "my phone's gone missing (again)", "I've lost my keys": find them
    (re.compile(r"^(?:(?:oh|ugh|argh|hmm|damn|so|and)[\s,]+)*(?P<thing>(?:my|our|the|mary's|"
                r"[a-z]+'s)\s+[a-z]+?)(?:'s|\s+is|\s+has|'ve|\s+have|\s+are|'re)?\s+"
                r"(?:gone\s+missing|missing|disappeared|vanished|lost)"
                r"(?:\s+(?:again|somewhere|today))*\s*[.!]*$", re.IGNORECASE),
     r"please find \g<thing>"),
    (re.compile(r"^(?:(?:oh|ugh|argh|hmm|damn|so|and)[\s,]+)*i\s*(?:'ve|\s+have)?\s+"
                r"(?:lost|misplaced)\s+(?P<thing>(?:my|our|the)\s+[a-z]+)"
                r"(?:\s+(?:again|somewhere|today))*\s*[.!]*$", re.IGNORECASE),
     r"please find \g<thing>"),
    # "while you're at it", "since you're going anyway": more of the task, as "too"
    (re.compile(r",?\s*\b(?:while|whilst|since)\s+you(?:'re|\s+are)\s+(?:at\s+it|going(?:\s+anyway)?|"
                r"up|there\s+anyway)\b", re.IGNORECASE),
     " too"),
    (re.compile(r"^(?:(?:and|oh|ok|okay|actually)[\s,]+)*add\s+(?P<n>\w+)\s+more\b",
                re.IGNORECASE),
     r"\g<n> more"),
)


# "he likes the small ones": a taste said of a person in the task is a quality of
# their part of it, as "make his the small one" is read (chatbot/dialogue_acts/fragments.py)
_TASTE = re.compile(
    r"^(?:(?:oh|and|but|actually|btw)[\s,]+)*(?P<who>he|she|they|i|(?-i:[A-Z][a-z]+))\s+"
    r"(?:likes|like|prefers|prefer|'d\s+prefer|would\s+prefer|only\s+eats|only\s+likes)\s+"
    r"(?:the\s+)?(?P<quality>[a-z]+)\s+(?:ones?|kind)\s*[.!]?$",
    re.IGNORECASE,
)
_WHOSE = {"he": "his", "she": "hers", "they": "theirs", "i": "mine"}


def _taste_said(match: re.Match[str]) -> str:
    who = match.group("who")
    whose = _WHOSE.get(who.lower(), f"{who}'s")
    return f"make {whose} the {match.group('quality')} one"


def in_dialogue_words(text: str) -> str:
    """Return ``text`` with each phrasing above in the words the acts read."""
    text = _TASTE.sub(_taste_said, text)
    for pattern, plain in _REPHRASINGS:
        text = pattern.sub(plain, text)
    # the parser's own softeners (chatbot/nlu/idioms.py); "give her X and him Y" in full
    return with_verbs_said_again(without_softening(text))
