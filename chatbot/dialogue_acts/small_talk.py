"""Small talk: thanks, praise and greetings get a friendly acknowledgement, not a refusal."""

from __future__ import annotations

from enum import StrEnum

from chatbot.nlu.answers import words_of


class Chat(StrEnum):
    """What a line of small talk does."""

    THANKS = "thanks"
    PRAISE = "praise"
    GREETING = "greeting"
    LAUGH = "laugh"
    """"haha", "just kidding": nothing to do and nothing to refuse."""


_THANKS = frozenset({"thanks", "thank", "thx", "ty", "tq", "thanx", "thankyou", "cheers", "ta"})
_PRAISE = frozenset({"great", "cool", "nice", "perfect", "awesome", "excellent", "brilliant",
                     "wonderful", "lovely", "amazing", "good", "well", "done", "job", "work",
                     "like", "that", "exactly", "fantastic", "sweet", "super", "neat", "bravo"})
_GREETING = frozenset({"hi", "hello", "hey", "hiya", "howdy", "morning", "evening",
                       "afternoon", "greetings", "yo", "how", "how's", "are", "you", "going",
                       "doing", "it", "is", "what's", "up", "day", "night"})
# words that may come with any of them and change nothing: "thanks so much, robot"
_SOFTENERS = frozenset({"so", "very", "much", "a", "lot", "you", "robot", "mate", "buddy",
                        "pal", "dear", "again", "for", "the", "help", "oh", "ok", "okay",
                        "yes", "yeah", "really", "there", "all", "haha", "lol", "ha",
                        "hehe", "wow", "just", "kidding", "joking", "that's", "it's",
                        "this", "is", "me", "good", "i", "appreciate", "it", "one"})
_REPLIES = {
    Chat.THANKS: "You're welcome.",
    Chat.PRAISE: "Glad to help.",
    Chat.GREETING: "Hello! Tell me what to do.",
    Chat.LAUGH: "OK.",
}


def small_talk(text: str) -> Chat | None:
    """Return what a line of small talk does; None if it asks or tells anything.

    Every word must be one of small talk: "thanks, bring me a coke" is a command.
    """
    words = words_of(text)
    if not words:
        return None
    if any(w not in _THANKS | _PRAISE | _GREETING | _SOFTENERS for w in words):
        return None
    if any(w in _THANKS for w in words):
        return Chat.THANKS
    if any(w in _GREETING - _SOFTENERS for w in words):
        return Chat.GREETING
    if any(w in _PRAISE - _SOFTENERS for w in words) or "good" in words:
        return Chat.PRAISE
    if words[0] in ("haha", "lol", "ha", "hehe", "just", "wow"):
        return Chat.LAUGH
    return None


def answer_to(chat: Chat) -> str:
    """Return the robot's line to a line of small talk."""
    return _REPLIES[chat]


def said_before(chat: Chat) -> str:
    """Return the robot's words to small talk said before a command ("Hello! Bring ...")."""
    return "Hello!" if chat is Chat.GREETING else ""
