"""Interruptions: "stop, bring me a beer instead", "wait, cancel that", "ok carry on".

A lead-in ("stop", "wait", "hold on", "no wait", "drop that") is said before the act
that matters; it is taken off, and whether it stops the task is kept. "instead" and
"instead of the coke" say that a command replaces the task, which a new command does
anyway, so they are taken off before the command is read (a parser reads "an orange
instead" as one noun).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from chatbot.dialogue_acts.small_talk import Chat, small_talk
from chatbot.nlu.answers import words_of
from chatbot.nlu.asides import is_aside
from kb.lexicon import verb_action

_STOPPING = ("stop", "halt", "drop that", "drop it", "forget that", "scrap that",
             "change of plan", "change of plans", "stop that", "stop it", "never mind that",
             "never mind", "nevermind", "forget it", "cancel that", "forget about it",
             "don't bother", "no need", "forget everything", "cancel everything",
             "cancel it", "scratch that")
"""Lead-ins that stop the task; only before more words (alone, "stop" is a cancel)."""
_PAUSING = ("no wait", "oh wait", "wait a second", "wait a minute", "wait a sec", "wait",
            "hold on", "hang on", "one moment", "one sec", "sorry", "sry", "oops", "hmm",
            "oh", "ah", "um", "uh", "well", "ok", "okay", "so")
_MARKED = frozenset({"wait", "wait a second", "wait a minute", "wait a sec", "hold on", "hang on",
                     "one moment", "one sec"})
"""Lead-ins that are verbs too: only a lead-in before a mark ("wait in the kitchen" is
a command, "wait, the red one" a correction)."""
_CORRECTING = frozenset({"no", "wait", "sorry", "sry", "oops"})
"""Words of a lead-in that make what follows a correction ("no wait, only two")."""
_SEPARATOR = r"\s*(?:[,.!;:\u2014-]+\s*|\s+)"
_DO_IT = frozenset({"do it", "do it anyway", "do it after all", "do it then", "please do",
                    "yes do it", "do it please", "please do it"})
_RESUME = frozenset({"carry on", "continue", "go on", "resume", "keep going", "go ahead",
                     "you can continue", "please continue", "carry on please",
                     "continue please", "go on then", "ok carry on", "ok continue",
                     "okay carry on", "okay continue", "as you were", "proceed"})


@dataclass(frozen=True)
class Interruption:
    """A lead-in taken off a line, and what follows it."""

    stops: bool
    """The lead-in stops the task ("stop, ...", "drop that, ...")."""
    correcting: bool
    """The lead-in says the rest corrects the task ("no wait, ...", "sorry, ...")."""
    rest: str
    """What follows the lead-in ("" when nothing does)."""


def interruption_of(text: str) -> Interruption | None:
    """Return the lead-ins said before the rest of a line; None when it has none."""
    rest, stops, correcting, found = text.strip(), False, False, False
    while True:
        lead = _lead_in(rest)
        if lead is None:
            break
        said, after = lead
        if said in _STOPPING and not after:
            break  # "stop" alone is a cancel, "drop it" alone a command
        found = True
        stops = stops or said in _STOPPING
        correcting = correcting or bool(_CORRECTING & set(said.split()))
        rest = after
    rest = _without_preamble(rest)
    return Interruption(stops, correcting, rest) if found else None


def _lead_in(text: str) -> tuple[str, str] | None:
    lower = text.lower()
    for said in (*_STOPPING, *_PAUSING):
        # a stopping lead-in needs a mark after it: "stop bringing it" is no lead-in
        marked = said in _STOPPING or said in _MARKED
        # "cancel that and go to the kitchen": "and" marks the end of a stop too
        stop_mark = r"\s*[,.!;:\u2014-]+\s*|\s+and\s+" if said in _STOPPING else None
        separator = stop_mark or (r"\s*[,.!;:\u2014-]+\s*" if marked else _SEPARATOR)
        # "actually, don't bother, ...": "actually" before a stop says nothing more
        before = r"(?:(?:actually|no|oh|ok|okay)\s*,?\s*)?" if said in _STOPPING else ""
        match = re.match(rf"{before}{re.escape(said)}(?:{separator}|\s*$)", lower)
        if match is not None:
            return said, text[match.end():].strip()
    return None


def _without_preamble(text: str) -> str:
    """Return the command after a preamble with no verb that ends in a colon
    ("something more important: bring Mary her book")."""
    before, colon, after = text.partition(":")
    if not colon or not after.strip():
        return text
    if any(verb_action(w) is not None for w in words_of(before)):
        return text
    return after.strip()


def small_talk_first(text: str) -> tuple[Chat, str] | None:
    """Return the small talk said before a command and the command ("Hello! bring me a
    coke", "haha just kidding. bring me an apple"); None when no sentence is small talk."""
    sentences = [s for s in re.split(r"(?<=[.!?])\s+", text.strip()) if s]
    for index in range(1, len(sentences)):
        chats = [small_talk(s) for s in sentences[:index]]
        if all(chats) and small_talk(" ".join(sentences[index:])) is None:
            first = chats[0]
            assert first is not None
            return first, " ".join(sentences[index:])
    return None


def resumed_but(text: str) -> str | None:
    """Return what is changed in a task taken up again ("ok go on then but the guest
    room not the bedroom": "the guest room not the bedroom"); None for no such line."""
    match = re.match(r"^(?P<resume>.+?)(?:,\s*|\s+)(?:but|only|except)\s+(?P<rest>.+)$", text,
                     re.IGNORECASE)
    if match is None or not is_resume(match.group("resume")):
        return None
    return match.group("rest")


def is_resume(text: str) -> bool:
    """Return True for "carry on", "ok continue": the stopped task goes on."""
    pieces = text.split(",")
    while len(pieces) > 1 and is_aside(pieces[-1]):
        pieces = pieces[:-1]  # "do take it, Mary wants to watch telly": why, not what
    words = words_of(",".join(pieces))
    while words and (words[0] in _BEFORE_RESUMING or words[:2] in _BEFORE_RESUMING_PAIRS):
        words = words[2:] if words[:2] in _BEFORE_RESUMING_PAIRS else words[1:]
    if words[:1] == ["do"] and words[-1:] in (["it"], ["them"]) and len(words) <= 3 and all(
        verb_action(w) is not None for w in words[1:-1]
    ):
        return True  # "do it after all", "do take it": the task called off, wanted again
    return " ".join(words) in _RESUME or " ".join(words) in _DO_IT


# said before "carry on": "sorry, false alarm, carry on", "my bad, you can continue"
_BEFORE_RESUMING = frozenset({"sorry", "oops", "ok", "okay", "oh", "no", "nah", "actually",
                              "wait", "right", "fine", "alright", "never", "mind", "nevermind"})
_BEFORE_RESUMING_PAIRS = (["false", "alarm"], ["my", "bad"], ["my", "mistake"],
                          ["all", "good"], ["it's", "fine"], ["its", "fine"])


_INSTEAD = re.compile(
    r"\s*,?\s*\b(?:instead(?:\s+of\s+[^,.;!?]+)?|rather\s+than\s+[^,.;!?]+)", re.IGNORECASE
)


def without_instead(text: str) -> str:
    """Return a command without "instead" / "instead of the coke" / "rather than X"."""
    return re.sub(r"\s+([,.;!?])", r"\1", " ".join(_INSTEAD.sub(" ", text).split()))


_STAYING = frozenset({("stay",), ("stay", "here"), ("stay", "there"), ("stay", "put"),
                      ("stay", "where", "you", "are"), ("wait", "here"), ("stand", "still"),
                      ("don't", "move"), ("do", "not", "move"), ("remain", "here"),
                      ("stay", "right", "there"), ("stay", "right", "here"),
                      ("don't", "go", "anywhere")})
_SOFTENERS = frozenset({"just", "please", "and", "ok", "okay", "so", "then", "now", "simply"})


def stays_put(text: str) -> bool:
    """Return True for "just stay here", "stay put", "don't move": said after a stop,
    the robot is to do nothing more (not to go to the speaker)."""
    words = tuple(w for w in words_of(text) if w not in _SOFTENERS)
    return words in _STAYING


def says_instead(text: str) -> bool:
    """Return True for a command said to replace something ("... instead (of me)")."""
    return _INSTEAD.search(text) is not None
