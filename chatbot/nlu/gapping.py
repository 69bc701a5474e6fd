"""Deliveries said in words the models misread, said again in full.

- A verb said once for two deliveries ("give her the green apple and him a towel"): the
  verb is said again before the second ("... and give him a towel"). The models read
  the second recipient as the object of nothing ("him a towel"), so the robot heard
  "take him"; said in full, each delivery is a clause of its own.
- A verb said once for two steps in order ("find James, then Alex"): "find James, then
  find Alex" (the models hang "Alex" on nothing and the second step is lost).
- "them both" for the two people spoken of last ("bring them both a beer"): "bring Ben a
  beer and bring Lisa a beer".
- A pronoun recipient before a possessive ("bring her Mary's book"): the models read
  "her" as whose the book is; "bring Mary's book to her" says the same.
"""

from __future__ import annotations

import re
from collections.abc import Callable

from kb.lexicon import plural_of, singulars_of, verb_action

HANDING_VERBS = ("give", "bring", "hand", "pass", "take", "get", "fetch", "grab")
"""Verbs that hand a thing to someone said right after them ("bring *me* a cup")."""
_HANDING = "|".join(HANDING_VERBS)
_WHOM = r"him|her|them|me|us|(?-i:[A-Z][a-z]+)"  # a pronoun, or a name as names are typed
_THING_START = r"(?:a|an|the|some|one|two|three|four|five|my|his|her|their|your|\d+)\b"
_GAPPED = re.compile(
    rf"\b(?P<verb>{_HANDING})\s+(?P<first>[\w']+\s+{_THING_START}[^,.;!?]*?)"
    rf"\s+and\s+(?P<second>(?:{_WHOM})\s+{_THING_START})",
    re.IGNORECASE,
)


# a thing said with its noun, and a second share of it for someone else
_THING = rf"(?P<thing>{_THING_START}[^,.;!?]*?\b(?P<noun>[a-z]+))"
_OTHER_SHARE = rf"\s+and\s+(?P<n>one|two|three|four|five|\d+)\s+(?:for|to)\s+(?P<other>{_WHOM})\b"
# "bring me two oranges and two for Mary"
_SHARE = re.compile(rf"\b(?P<verb>{_HANDING})\s+(?P<whom>{_WHOM})\s+{_THING}{_OTHER_SHARE}",
                    re.IGNORECASE)
# "one coke for me and two for Mary": the person said after the thing
_SHARE_AFTER = re.compile(
    rf"\b(?P<verb>{_HANDING})\s+{_THING}\s+(?P<to>for|to)\s+(?P<whom>{_WHOM}){_OTHER_SHARE}",
    re.IGNORECASE)


def with_shares_said_in_full(text: str) -> str:
    """Return "bring me two oranges and bring Mary two oranges" for "bring me two oranges
    and two for Mary" (the models hang the second number on the first thing, and the
    robot heard four oranges for me)."""
    def said(match: re.Match[str]) -> str:
        noun, count = match.group("noun"), match.group("n")
        noun = _counted_form(noun, count)
        return (f"{match.group('verb')} {match.group('whom')} {match.group('thing')} and "
                f"{match.group('verb').lower()} {match.group('other')} {count} {noun}")
    def said_after(match: re.Match[str]) -> str:
        noun, count = match.group("noun"), match.group("n")
        noun = _counted_form(noun, count)
        verb, to = match.group("verb"), match.group("to")
        return (f"{verb} {match.group('thing')} {to} {match.group('whom')} and "
                f"{verb.lower()} {count} {noun} {to} {match.group('other')}")
    return _SHARE_AFTER.sub(said_after, _SHARE.sub(said, text))


def _counted_form(noun: str, count: str) -> str:
    """Return the noun as said of ``count`` ("oranges" of one: "orange")."""
    if count.lower() in ("one", "1"):
        return next((s for s in singulars_of(noun) if plural_of(s) == noun), noun)
    return noun if noun.endswith("s") else plural_of(noun)


def with_verbs_said_again(text: str) -> str:
    """Return the text with a handing verb said again after "and" where it was left
    out between a second recipient and thing; the text itself otherwise."""
    return _GAPPED.sub(
        lambda m: f"{m.group('verb')} {m.group('first')} and {m.group('verb').lower()} "
                  f"{m.group('second')}",
        text,
    )


_POSSESSED_AFTER_PRONOUN = re.compile(
    rf"\b(?P<verb>{_HANDING})\s+(?P<whom>her|him|them|me|us)\s+"
    r"(?P<thing>(?:(?-i:[A-Z][a-z]+)'s|my|his|her|their|your|our)\s+[a-z]+)\b",
    re.IGNORECASE,
)


def with_recipient_after(text: str, someone_else: Callable[[str, str], str | None]) -> str:
    """Return "bring Mary's book to Lisa" for "bring her Mary's book" said of Lisa; the
    text itself when no pronoun recipient stands before a possessive.

    ``someone_else(pronoun, owner)`` names whom the pronoun means other than the owner
    ("her" before "Mary's" is not Mary); where it names no one the pronoun stays.
    """
    def said_in_full(match: re.Match[str]) -> str:
        thing = match.group("thing")
        owner = thing.split()[0].removesuffix("'s").lower()
        whom = someone_else(match.group("whom"), owner) or match.group("whom")
        return f"{match.group('verb')} {thing} to {whom}"

    return _POSSESSED_AFTER_PRONOUN.sub(said_in_full, text)


# (verbs of one object: with a handing verb the recipient would be lost, and the models
# read "bring me the water, then the apple" right)
_STEP_VERBS = r"find|locate|look\s+for|search\s+for|visit|meet|check\s+on|greet|approach"
_THEN_GAPPED = re.compile(
    rf"^(?P<lead>.*?\b)?(?P<verb>{_STEP_VERBS})\s+(?P<first>[^,;.]+?)\s*,?\s+(?:and\s+)?then\s+"
    r"(?P<second>(?-i:[A-Z][a-z]+)|(?:the|a|an|my|his|her|their)\s+[a-z]+(?:\s+[a-z]+)?)"
    r"(?P<end>\s*[.!?]?)$",
    re.IGNORECASE,
)


def with_step_verbs_said_again(text: str) -> str:
    """Return "find James, then find Alex" for "find James, then Alex"; the text itself
    when the step after "then" has a verb of its own."""
    match = _THEN_GAPPED.match(text.strip())
    if match is None or verb_action(match.group("second").split()[-1].lower()) is not None:
        return text
    lead = match.group("lead") or ""
    return (f"{lead}{match.group('verb')} {match.group('first')}, then "
            f"{match.group('verb').lower()} {match.group('second')}{match.group('end')}")


_BOTH = re.compile(
    rf"\b(?P<verb>{_HANDING})\s+(?:them\s+both|both\s+of\s+them|each\s+of\s+them|them\s+each)"
    r"\s+(?P<thing>[^,.;!?]+)",
    re.IGNORECASE,
)


def with_both_named(text: str, people: tuple[str, str] | None) -> str:
    """Return "bring Ben a beer and bring Lisa a beer" for "bring them both a beer" with
    ``people`` the two spoken of last; the text itself when there are not two."""
    if people is None:
        return text
    first, second = people
    return _BOTH.sub(
        lambda m: f"{m.group('verb')} {first} {m.group('thing')} and "
                  f"{m.group('verb').lower()} {second} {m.group('thing')}",
        text,
    )
