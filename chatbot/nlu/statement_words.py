"""The words of statements of fact (chatbot.nlu.statements): plain data, edited by hand."""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

from chatbot.nlu.sequence import FIRST_LEADS, LATER_LEADS

COPULAS = frozenset({"is", "are", "was", "were", "'s", "'re", "'m", "am", "be", "been", "being"})

# Words that may stand between a subject and its place besides verbs in -ing/-ed/-s:
# modals and adverbs, which say nothing of place alone ...
ADVERBS = frozenset(
    {
        "can", "could", "should", "might", "may", "will", "must", "'ll", "would",
        "now", "still", "probably", "usually", "always", "often", "right", "just", "already",
        "currently", "also", "too", "over", "back", "out", "asleep", "awake", "here",
        "maybe", "definitely", "sometimes", "normally", "again", "somewhere", "all",
        "both", "up", "down", "off", "upstairs", "downstairs", "not", "really", "sound",
        "fast", "finally", "recently", "earlier", "then",
    }
)
# ... and the irregular verbs of being somewhere or going there, which do.
STATE_VERBS = frozenset(
    {
        "found", "went", "gone", "go", "come", "came", "sit", "sat", "stand", "stood", "lie",
        "lay", "stay", "live", "wait", "hang", "hung", "ran", "run", "hide", "sleep", "slept",
        "work", "eat", "ate", "read", "rest", "left", "be",
    }
)

# Verbs of putting: the thing after them is what the fact is about ("Mary left her cup
# on the table"), the subject perhaps its owner.
PLACING_VERBS = frozenset(
    {
        "left", "leave", "leaves", "put", "puts", "placed", "dropped", "set", "forgot",
        "keep", "keeps", "kept", "stored", "stores", "hid", "hides", "stashed", "threw",
        "took", "taken", "brought", "carried", "moved", "dumped", "stuck", "popped",
        "tucked", "parked", "stacked", "hung", "find", "see",
    }
)
# Verbs of putting a thing that a speaker says of themself ("I left my cup on the desk",
# "you'll find the cups in the cupboard"): their thing is what the fact is about.
SPEAKER_SUBJECTS = frozenset({"i", "we", "you"})
# What a speaker's placing verb may have before it ("I've just put", "you'll find").
SPEAKER_AUXILIARIES = frozenset(
    {"'ve", "have", "had", "'d", "just", "already", "probably", "think", "'ll", "will",
     "can", "could", "should", "might", "may", "must", "always", "usually", "normally",
     "often", "sometimes", "also", "recently", "earlier", "accidentally"}
)

# Longest first: "next to" before "to", "in front of" before "in".
PLACE_PREPOSITIONS = (
    "on top of", "in front of", "inside of", "next to", "close to", "near to", "over by",
    "out in", "down in", "up in", "back in", "inside", "into", "onto", "beside", "behind",
    "under", "near", "by", "in", "on", "at", "to",
)

POSSESSIVES = frozenset({"my", "our", "her", "his", "their"})

# What someone is to the speaker, and the gender the word says (None: either).
RELATIONS: Mapping[str, str | None] = MappingProxyType(
    {
        "sister": "female", "mother": "female", "mom": "female", "mum": "female",
        "daughter": "female", "wife": "female", "aunt": "female", "niece": "female",
        "grandmother": "female", "grandma": "female", "girlfriend": "female",
        "brother": "male", "father": "male", "dad": "male", "son": "male",
        "husband": "male", "uncle": "male", "nephew": "male", "grandfather": "male",
        "grandpa": "male", "boyfriend": "male",
        "friend": None, "cousin": None, "guest": None, "neighbour": None, "neighbor": None,
        "colleague": None, "partner": None, "roommate": None, "flatmate": None,
        "kid": None, "child": None, "visitor": None, "nanny": None, "boss": None,
        "teacher": None, "parent": None, "grandchild": None, "godson": "male",
        "goddaughter": "female", "buddy": None, "pal": None, "coworker": None,
    }
)

# Capitalised words that are no one's name.
NOT_NAMES = frozenset(
    {
        "the", "a", "an", "there", "here", "this", "that", "these", "those", "it", "he",
        "she", "they", "we", "you", "i", "my", "your", "our", "his", "her", "their",
        "something", "someone", "somebody", "nothing", "nobody", "everything", "everyone",
        "everybody", "anything", "anyone", "what", "where", "who", "why", "how", "when",
        "which", "please", "ok", "okay", "yes", "no", "hey", "hi", "hello", "thanks",
        "and", "but", "so", "then", "now", "also", "just", "well", "oh", "robot", "one",
        "some", "all", "both", "each", "every", "can", "could", "would", "should", "will",
        "is", "are", "was", "were", "do", "does", "did", "not", "if", "maybe", "today",
        "thank", "thx", "ty", "cheers", "great", "good", "cool", "fine", "sorry",
        "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "on", "in",
    }
)

# Openings that say nothing of the fact ("I think the coke is in the fridge").
LEAD_INS: tuple[tuple[str, ...], ...] = tuple(
    tuple(phrase.split())
    for phrase in (
        "i think", "i believe", "i guess", "by the way", "just so you know", "fyi", "btw",
        "hey", "oh", "ok", "okay", "so", "well", "also", "and", "but", "um", "uh", "hmm",
        "actually", "no wait", "wait", "look", "listen", "note that", "remember that",
        "i'm sure", "you know", "robot", "yes", "yeah", "no", "oh and", "then",
    )
) + tuple(
    # "first, ...", "after that, ...": where the turn comes in the task ("next" may start
    # a place: "next to the sofa is a cup")
    lead for lead in (*FIRST_LEADS, *LATER_LEADS) if lead[-1] != "next"
)

# Clauses of nothing but these say nothing to do ("hey, the cup is in the kitchen").
FILLERS = frozenset(
    {
        "hey", "hi", "hello", "oh", "ok", "okay", "so", "well", "um", "uh", "hmm", "wait",
        "no", "yes", "yeah", "look", "listen", "robot", "actually", "btw", "fyi", "please",
        "and", "also", "then", "now", "sorry", "right", "alright",
    }
)

# Words that may follow the place ("the cup is in the kitchen now").
TRAILING = frozenset(
    {
        "now", "too", "again", "already", "still", "probably", "today", "right", "i",
        "think", "please", "though", "then", "as", "well", "at", "the", "moment", "anyway",
        "somewhere", "i'm", "sure", "by", "way", "either", "also", "currently", "maybe",
        # who is there too ("Emma is in the study with me")
        "with", "me", "us", "him", "her", "them",
        # when ("in the evening", "since yesterday", "earlier")
        "in", "since", "yesterday", "earlier", "tonight", "evening", "morning", "afternoon",
        "night", "usually", "normally", "always", "all", "day", "for", "ages", "last",
        "week", "this", "a", "while", "ago", "often", "sometimes", "lately", "before",
    }
)
