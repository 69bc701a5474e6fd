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
- "water's fine" (after a change): "no, water"; "two is enough": "just two".
- "I do want it after all": "carry on"; "the mug is the blue one": "no, the blue mug".
- "she prefers pepsi, swap it": "make hers a pepsi".
"""

from __future__ import annotations

import re

from chatbot.nlu.gapping import with_step_verbs_said_again, with_verbs_said_again
from chatbot.nlu.idioms import without_softening

# Said before and after a thing gone missing: "ugh, my phone's gone missing again".
_SIGH = r"^(?:(?:oh|ugh|argh|hmm|damn|so|and)[\s,]+)*"
_AGAIN = r"(?:\s+(?:again|somewhere|today))*\s*[.!]*$"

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
    (re.compile(rf"{_SIGH}(?P<thing>(?:my|our|the|[a-z]+'s)\s+[a-z]+?)"
                r"(?:'s|\s+is|\s+has|'ve|\s+have|\s+are|'re)?\s+"
                rf"(?:gone\s+missing|missing|disappeared|vanished|lost){_AGAIN}", re.IGNORECASE),
     r"please find \g<thing>"),
    (re.compile(rf"{_SIGH}i\s*(?:'ve|\s+have)?\s+(?:lost|misplaced)\s+"
                rf"(?P<thing>(?:my|our|the)\s+[a-z]+){_AGAIN}", re.IGNORECASE),
     r"please find \g<thing>"),
    # "while you're at it", "since you're going anyway": more of the task, as "too"
    (re.compile(r",?\s*\b(?:while|whilst|since)\s+you(?:'re|\s+are)\s+(?:at\s+it|going(?:\s+anyway)?|"
                r"up|there\s+anyway)\b", re.IGNORECASE),
     " too"),
    # "ugh nvm water's fine", "the red one will do": that one, not what the task has now
    # (said after a word of giving in, or of a thing: "Mary is fine" is about Mary)
    (re.compile(r"^(?:(?:ugh|oh|ok|okay|nvm|never\s+mind|actually|no|hmm|fine)[\s,]+)+"
                r"(?P<what>(?:a\s+|an\s+|the\s+)?(?!(?:that|this|it|that's|it's)\b)[a-z]+"
                r"(?:\s+one)?)(?:'s|\s+is|\s+will\s+do|\s+would\s+be)\s*"
                r"(?:fine|ok|okay|good|alright|all\s+right|enough)?(?:\s+then|\s+after\s+all)?"
                r"\s*[.!]?$", re.IGNORECASE),
     r"no, \g<what>"),
    (re.compile(r"^(?P<what>(?:a|an|the)\s+[a-z]+(?:\s+one)?)(?:'s|\s+is|\s+will\s+do|\s+would\s+be)\s*"
                r"(?:fine|ok|okay|good|alright|all\s+right|enough)?(?:\s+then|\s+after\s+all)?"
                r"\s*[.!]?$", re.IGNORECASE),
     r"no, \g<what>"),
    # "two is enough", "just the one": that many
    (re.compile(r"^(?:(?:hmm|oh|ok|okay|actually|no|well)[\s,]+)*(?P<n>\d+|one|two|three|four|five|six|seven|eight|nine|ten)(?P<whom>\s+for\s+(?:me|him|her|them|us|[a-z]+))?\s+(?:is|are|will\s+do|"
                r"would\s+do|should\s+do)\s+(?:enough|plenty|fine|ok)\s*[.!]?$", re.IGNORECASE),
     r"no, just \g<n>\g<whom>"),
    # "just one for me", "only two for Mary": fewer for that person, a correction
    (re.compile(r"^(?P<how>just|only)\s+(?P<n>\d+|one|two|three|four|five|six)\s+(?P<whom>for\s+"
                r"(?:me|him|her|them|us|[a-z]+))\s*(?:please|thanks)?\s*[.!]?$", re.IGNORECASE),
     r"no, \g<how> \g<n> \g<whom>"),
    (re.compile(r"\bjust\s+the\s+one\b", re.IGNORECASE), "just one"),
    # "actually yeah, I do want it (after all)": the task called off goes on
    (re.compile(r"^(?:(?:actually|oh|ok|okay|yes|yeah|well|no|wait)[\s,]+)*i\s+(?:do\s+)?"
                r"(?:want|need)\s+(?:it|that|them)(?:\s+after\s+all)?\s*[.!]?$", re.IGNORECASE),
     "carry on"),
    # "the mug is the blue one": the task's mug is the blue one
    (re.compile(r"^(?:(?:oh|and|actually|btw)[\s,]+)*the\s+(?P<kind>[a-z]+)\s+(?:is|'s|I\s+mean\s+is)\s+"
                r"the\s+(?P<which>[a-z]+)\s+one\s*[.!]?$", re.IGNORECASE),
     r"no, the \g<which> \g<kind>"),
    # "she prefers pepsi (, swap it)": her part of the task is a pepsi
    (re.compile(r"^(?:(?:oh|and|actually|btw|wait)[\s,]+)*(?P<who>he|she|they|(?-i:[A-Z][a-z]+))"
                r"\s+(?:prefers|would\s+prefer|'d\s+prefer|would\s+rather\s+have|"
                r"'d\s+rather\s+have)\s+(?P<thing>(?:a\s+|an\s+)?[a-z]+)"
                r"(?:\s*,?\s*(?:so\s+)?(?:swap|change)\s+(?:it|that))?\s*[.!]?$", re.IGNORECASE),
     lambda m: f"make {_whose(m.group('who'))} {_with_article(m.group('thing'))}"),
    # "can you find me a blanket": bring it (finding it *for* someone is bringing it)
    (re.compile(r"\b(?:find|get\s+hold\s+of|track\s+down|dig\s+out)\s+(?P<whom>me|us|him|her|them|"
                r"(?-i:[A-Z][a-z]+))\s+(?=(?:a|an|some|the|my|his|her|their|one|two|three)\b)",
                re.IGNORECASE),
     r"bring \g<whom> "),
    # "whatever colour", "small or big, doesn't matter": no quality asked for
    (re.compile(r"^(?:(?:oh|and|ok|okay)[\s,]+)*(?:(?:whatever|any)\s+(?:colou?r|size|kind|one)|"
                r"[a-z]+\s+or\s+[a-z]+,?\s+(?:it\s+)?(?:doesn'?t|does\s+not)\s+matter|"
                r"(?:colou?r|size)\s+(?:doesn'?t|does\s+not)\s+matter)(?:\s+really)?\s*[.!]?$",
                re.IGNORECASE),
     "any will do"),
    # "split them: two for Mary and one for James": the shares say it
    (re.compile(r"^(?:(?:actually|ok|okay|so|and|no)[\s,]+)*(?:split|divide|share)\s+"
                r"(?:them|it|those|these)(?:\s+up)?(?:\s+(?:like\s+this|so))?\s*[:,\u2014-]\s*",
                re.IGNORECASE),
     ""),
    # "on second thought(s), ...": a change of mind, as "actually" says
    (re.compile(r"^on\s+second\s+thoughts?\b,?\s*", re.IGNORECASE), "actually, "),
    # "go to the guest room, then the bedroom, then back to me": come back
    (re.compile(r"\b(then|and)\s+back\s+(to\s+me|here|to\s+you)\b", re.IGNORECASE),
     r"\1 come back \2"),
    # "green ones if u can find them": the condition asks nothing more
    (re.compile(r",?\s+if\s+(?:you|u)\s+can(?:\s+(?:find|get|see|spot)\s+(?:them|it|one|some|any))?"
                r"\s*[.!]?$", re.IGNORECASE),
     ""),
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


def _whose(who: str) -> str:
    return _WHOSE.get(who.lower(), f"{who}'s")


def _with_article(thing: str) -> str:
    if thing.split()[0].lower() in ("a", "an"):
        return thing
    return f"{'an' if thing[0].lower() in 'aeiou' else 'a'} {thing}"


def _taste_said(match: re.Match[str]) -> str:
    return f"make {_whose(match.group('who'))} the {match.group('quality')} one"


_WHILE_THERE_FIRST = re.compile(
    r"^\s*(?:(?:oh|ok|okay|and)[\s,]+)*(?:while|since|when)\s+you(?:'re|re|\s+are)\s+"
    r"(?:in\s+)?(?:there|at\s+it|up)\b[\s,]*", re.IGNORECASE)


def in_dialogue_words(text: str) -> str:
    """Return ``text`` with each phrasing above in the words the acts read."""
    text = _TASTE.sub(_taste_said, text)
    # said first, "while you're there" makes the line more of the task, not a new one
    # (the softener alone goes below: said after a command it changes nothing)
    text = _WHILE_THERE_FIRST.sub("and ", text)
    for pattern, plain in _REPHRASINGS:
        text = pattern.sub(plain, text)
    # the parser's own softeners (chatbot/nlu/idioms.py); "give her X and him Y" in full
    return with_step_verbs_said_again(with_verbs_said_again(without_softening(text)))
