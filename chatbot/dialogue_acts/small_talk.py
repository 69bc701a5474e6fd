"""Small talk: thanks, praise and greetings get a friendly acknowledgement, not a refusal."""

from __future__ import annotations

from enum import StrEnum

from chatbot.nlu.answers import longest_at, words_of
from kb.lexicon import Lexicon


class Chat(StrEnum):
    """What a line of small talk does."""

    THANKS = "thanks"
    PRAISE = "praise"
    GREETING = "greeting"
    FEELING = "feeling"
    """"I'm so tired", "it's hot today": how the person is, with nothing asked."""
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
    Chat.FEELING: "I see. Tell me if I can bring you something.",
}


_BEING = frozenset({"i'm", "im", "i", "am", "it's", "its", "it", "is", "feel", "feeling",
                    "so", "very", "really", "quite", "a", "bit", "little", "kind", "of",
                    "today", "outside", "in", "here", "ugh", "oh", "wow", "man", "pretty",
                    "kinda", "sooo", "too", "just", "bored", "tired", "sleepy", "exhausted",
                    "sad", "happy", "fine", "okay", "ok", "good", "great", "lonely", "busy",
                    "hot", "cold", "warm", "sunny", "rainy", "nice", "lovely", "boring",
                    "late", "early", "stressed", "worn", "out", "weather", "the", "sick",
                    "grumpy", "excited", "well"})
_FEELINGS = frozenset({"bored", "tired", "sleepy", "exhausted", "sad", "happy", "lonely", "busy",
                       "hot", "cold", "warm", "sunny", "rainy", "boring", "stressed", "sick",
                       "grumpy", "excited", "late", "early"})
"""How a person or the day is. Hunger and thirst are needs, read as requests elsewhere."""


def small_talk(text: str) -> Chat | None:
    """Return what a line of small talk does; None if it asks or tells anything.

    Every word must be one of small talk: "thanks, bring me a coke" is a command.
    """
    words = words_of(text)
    if not words:
        return None
    if all(w in _BEING for w in words) and any(w in _FEELINGS for w in words):
        return Chat.FEELING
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


_SEEMING = frozenset({"looks", "look", "seems", "seem", "is", "feels", "feel", "s", "got",
                      "gets", "getting", "must", "be"})
_STATES = _FEELINGS | {"hungry", "thirsty", "starving", "parched", "peckish", "ill", "unwell"}


def person_remarked_on(text: str, lexicon: Lexicon) -> str | None:
    """Return the person a remark is about ("James looks hungry", "Mary's so tired"), the
    reason for a command said with it; None if the text is no such remark."""
    words = words_of(text.replace("'s ", " 's "))  # "Alex's thirsty": alex, s, thirsty
    match = longest_at(words, 0, lexicon) if words else None
    if match is None or match[1].top != "human" or not match[1].is_entity:
        return None
    rest = words[match[0]:]
    if not rest or rest[-1] not in _STATES:
        return None
    if all(w in _SEEMING or w in _BEING or w in _STATES for w in rest[:-1]):
        return match[1].name
    return None
