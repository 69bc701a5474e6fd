"""Order a person states between the parts of a command ("give me the water, then the
apple"): the clause said after a "then" is done after the clauses before it.

Only words that say order count, and only where they stand between the previous
clause's verb and this clause's verb (or before the verb of a new sentence): "then",
"after that", "afterwards", "finally". Words that also do other work ("next" in "the
next room", "later") count only as adverbs of this clause's verb.
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING

from chatbot.nlu.parse import Parse, Sentence, Word
from kb.lexicon import verb_action

if TYPE_CHECKING:
    from chatbot.nlu.clauses import Clause

ORDER_WORDS = frozenset({"then", "afterwards", "afterward", "finally", "lastly", "subsequently"})
"""Words that say "after what was said before" wherever they stand."""

ORDER_ADVERBS = frozenset({"next", "later", "after"})
"""Words that say it only as an adverb of the verb ("and next, give ..." / "after, ...")."""

ORDER_FILLERS = ORDER_WORDS | ORDER_ADVERBS | {"first", "firstly", "before", "once"}
"""Words of order a command may carry that name nothing to act on ("first, ...")."""

_AFTER_THAT = frozenset({"that", "this", "which", "it"})

# Words that open a turn to say where in the task it comes. A later turn that opens with
# one of LATER_LEADS adds its command after the task ("after that, put it on the desk",
# "secondly, bring me a beer"); FIRST_LEADS open the first part ("first, go to the
# kitchen") and, like the later ones, are no subject of a statement.
LATER_LEADS: tuple[tuple[str, ...], ...] = tuple(
    tuple(phrase.split())
    for phrase in (
        "then", "and then", "after that", "after this", "afterwards", "and afterwards",
        "next", "and next", "finally", "and finally", "lastly", "and lastly", "second",
        "secondly", "third", "thirdly", "and after that", "after which", "later",
        "subsequently", "after both", "and after both", "after all that", "and after all that",
        "after those", "after everything", "and after everything", "when that's done",
    )
)
FIRST_LEADS: tuple[tuple[str, ...], ...] = tuple(
    tuple(phrase.split())
    for phrase in ("first", "firstly", "first of all", "to start", "to start with",
                   "to begin with", "first off", "for a start", "before anything else",
                   "before that", "before this", "before you do that", "before doing that",
                   "before you do anything else", "but first", "but before that")
)
# "once you've done that", "when you're finished", "after that's done": the turn comes
# after the task, as "after that" says. Matched on a turn's words joined by spaces, with
# contractions cut off their word ("you 've"), as chatbot.nlu.answers.words_of cuts them.
_DONE_LEAD = re.compile(
    r"(?:once|when|after|as soon as) (?:(?:you(?: ?'ve| ?'re| have| are)?|that(?: ?'s| is)?"
    r"|this(?: ?'s| is)?|it(?: ?'s| is)?) )?(?:done|finished|through|complete)"
    r"(?: (?:with )?(?:that|this|it))?(?= |$)"
)


def done_lead(words: tuple[str, ...]) -> tuple[str, ...]:
    """Return the words at the start that say "once you have done that", () if none;
    also a clause of the task's own step said as the time ("after you bring it to me,
    ...", "when you're in the kitchen, ..."), up to the verb of the command after it."""
    match = _DONE_LEAD.match(" ".join(words))
    if match:
        return words[: len(match.group().split())]
    if len(words) < 4 or words[0] not in _WHEN or words[1] not in YOU:
        return ()
    verbs = [i for i in range(2, len(words)) if verb_action(words[i]) is not None
             and words[i - 1] not in ("to", "and")]
    if verbs and verbs[0] == 2:
        verbs = verbs[1:]  # the clause's own verb ("after you *bring* it to me")
    return words[: verbs[0]] if verbs else words  # "when you're in the kitchen," alone


_WHEN = frozenset({"once", "when", "after", "whenever", "while", "if"})
YOU = frozenset({"you", "you're", "you've", "you'd", "u", "ur"})
"""The robot, as people write "you"."""


def said_after(clause: Clause, previous: Clause | None, parse: Parse) -> bool:
    """Return True when ``clause`` is said to come after ``previous`` (the clause before
    it in the utterance)."""
    if previous is None:
        return False
    start = previous.verb.id if previous.sentence == clause.sentence else 0
    return order_between(parse.sentences[clause.sentence], start, clause.verb.id, clause.verb.id)


def order_between(sentence: Sentence, start: int, end: int, verb: int) -> bool:
    """Return True when the words strictly between ids ``start`` and ``end`` say that
    what follows comes after ("bring me the water and *then* the apple"); ``verb`` is
    the id of the verb the words would be adverbs of."""
    between = [w for w in sentence.words if start < w.id < end]
    return any(_says_order(word, between, verb) for word in between)


def _says_order(word: Word, between: list[Word], verb: int) -> bool:
    text = word.text.lower()
    if text in ORDER_WORDS:
        return True
    if text == "after":
        # "after that, bring me ...": "after" with "that" right behind it
        following = next((w for w in between if w.id == word.id + 1), None)
        if following is not None and following.text.lower() in _AFTER_THAT:
            return True
    return text in ORDER_ADVERBS and word.deprel == "advmod" and word.head == verb
