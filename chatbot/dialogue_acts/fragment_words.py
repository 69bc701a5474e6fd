"""The words a fragment is read by: markers of what it does ("too", "actually", "the
other way round"), and the small words it may hold ("please", "for", "the")."""

from __future__ import annotations

from enum import StrEnum


class Mode(StrEnum):
    """What a fragment does to the last task."""

    ADD = "add"
    """One more task like the last, with what the fragment names ("Mary too")."""
    REPLACE = "replace"
    """The last task with what the fragment names instead ("actually three")."""
    SWAP = "swap"
    """The things of the last two tasks exchanged ("the other way round")."""
    FIRST = "first"
    """The tasks with what the fragment names done before the others ("the water first")."""
    LAST = "last"
    """The tasks with what the fragment names done after the others ("Mary last")."""
    EACH = "each"
    """What the fragment names said of every part of the task ("just one each")."""
    REFINE = "refine"
    """A kind of the thing asked for, said alone: "a pepsi" after "something to drink"."""


MARKERS: dict[tuple[str, ...], Mode] = {
    ("too",): Mode.ADD,
    ("also",): Mode.ADD,
    ("as", "well"): Mode.ADD,
    ("same", "for"): Mode.ADD,
    ("the", "same", "for"): Mode.ADD,
    ("another",): Mode.ADD,
    ("more",): Mode.ADD,
    ("plus",): Mode.ADD,
    ("after", "that"): Mode.ADD,
    ("afterwards",): Mode.ADD,
    ("after",): Mode.ADD,
    ("after", "all"): Mode.REPLACE,
    ("either",): Mode.ADD,
    ("no",): Mode.REPLACE,
    ("actually",): Mode.REPLACE,
    ("instead",): Mode.REPLACE,
    ("rather",): Mode.REPLACE,
    ("i", "meant"): Mode.REPLACE,
    ("i", "said"): Mode.REPLACE,
    ("i", "told", "you"): Mode.REPLACE,
    ("i", "mean"): Mode.REPLACE,
    ("meant",): Mode.REPLACE,
    ("make", "it"): Mode.REPLACE,
    ("make", "that"): Mode.REPLACE,
    ("make", "them"): Mode.REPLACE,
    ("change", "it", "to"): Mode.REPLACE,
    ("change", "that", "to"): Mode.REPLACE,
    ("only",): Mode.REPLACE,
    ("better",): Mode.REPLACE,
    ("sorry",): Mode.REPLACE,
    ("other", "way", "round"): Mode.SWAP,
    ("other", "way", "around"): Mode.SWAP,
    ("the", "other", "way", "round"): Mode.SWAP,
    ("the", "other", "way", "around"): Mode.SWAP,
    ("swap", "them"): Mode.SWAP,
    ("switch", "them"): Mode.SWAP,
    ("vice", "versa"): Mode.SWAP,
    ("each",): Mode.EACH,
    ("apiece",): Mode.EACH,
    ("first",): Mode.FIRST,
    ("before", "that"): Mode.FIRST,
    ("last",): Mode.LAST,
    ("at", "the", "end"): Mode.LAST,
}
USING = frozenset({"use"})
"""Verbs that name the thing meant when they open a fragment ("oh and use the red cup")."""
USING_AFTER = frozenset({"and", "oh", "just", "then", "please", "no", "actually"})
STARTS: dict[str, Mode] = {"and": Mode.ADD, "then": Mode.ADD}
"""Words that add to the task only when they open the fragment ("and for Mary?")."""
NEGATIONS = frozenset({"not", "n't", "nope"})
PREPOSITIONS = frozenset({"for", "to", "from", "on", "in", "into", "onto", "at", "with"})
ARTICLES = {"the": True, "this": True, "that": True, "a": False, "an": False}
ONE = frozenset({"one", "ones"})
KIND_WORDS = frozenset({"kind", "sort", "type", "variety"})
"""Words that stand for the thing after a quality, as "one" does: "the green kind"."""
ANY_WORDS = frozenset({"any", "whatever", "whichever"})
QUALITY_NAMES = frozenset({"colour", "color", "size"})
ANY_QUALITY = "any"
"""The colour or size of "any colour": the quality the task had is dropped."""
OF_THEM = frozenset({"them", "those", "these"})
"""What follows "one of" when the number is a part of the task's things."""
HEDGES: tuple[tuple[str, ...], ...] = (
    ("i", "think"), ("i", "guess"), ("i", "suppose"), ("i", "reckon"), ("i", "'d", "say"),
    ("i", "would", "say"), ("maybe",), ("perhaps",), ("probably",), ("possibly",),
)
"""Words of doubt that leave what a fragment names as it is: "an orange I think"."""
PRAISE = frozenset({"great", "perfect", "lovely", "nice", "good", "ideal", "brilliant",
                    "awesome", "grand", "super", "wonderful", "best"})
"""Words of how welcome a thing is ("a beer would be great"), read before the sizes
("great" is big in "a great big bowl", never in a fragment's praise)."""
PEOPLE_PRONOUNS = frozenset({"him", "her", "he", "she"})
SPEAKER_WORDS = frozenset({"me", "myself", "i", "us"})
WANTING = frozenset({"wants", "want", "wanted", "needs", "need", "would", "like", "likes",
                     "gets", "'d", "could", "use", "have", "has", "should", "too"})
"""Verbs of wanting that say who a thing is for: "Jamie wants one too"."""
FILLERS = frozenset({"please", "pls", "plz", "oh", "ok", "okay", "so", "just", "if", "there",
                     "is", "are", "it", "them", "they", "that's", "it's", "well", "yes",
                     "yeah", "hmm", "um", "wait", "again", "then", "of", "one", "ones",
                     "quick", "while", "you're", "at", "as", "all", "ah", "now", "way",
                     "round", "around", "same", "thing", "be", "fine", "will", "do", "for",
                     "and", "but", "or", "some", "though", "anyway", "listen", "enough", "plenty"})
