"""Verbs that are a robot action only in some company: "go see Mary", "wait in the kitchen".

"see" alone is what people say of what they see ("I see the cup"); after "go" or
"come" it asks the robot to find someone and go to them. "wait" and "stay" are no
action of the robot's; with a place ("go and wait in the kitchen") they say where to
be, and with none, or only "there", after another task ("meet James at the counter
and wait there") they add nothing to do.
"""

from __future__ import annotations

from chatbot.nlu.parse import Sentence, Word
from kb.frames import Action
from kb.lexicon_words import AFTER_GO_VERBS, LIGHT_VERBS, STAY_VERBS

_JOINERS = frozenset({"and", "to", ",", "then"})


def lemma_text(word: Word) -> str:
    return word.lemma.lower() if word.lemma and word.lemma != "_" else word.text.lower()


def company_action(sentence: Sentence, word: Word) -> Action | None:
    """Return the action ``word`` names in its company, None if it names none there."""
    lemma = lemma_text(word)
    if lemma in AFTER_GO_VERBS and after_light_verb(sentence, word):
        return AFTER_GO_VERBS[lemma]
    if lemma in STAY_VERBS and not _has_subject(sentence, word) and (
        word.upos == "VERB" or after_light_verb(sentence, word)
    ):
        # "go and stand by the fridge" with "stand" tagged a noun: still where to be
        return Action.MOVE
    return None


def is_stay_verb(word: Word) -> bool:
    return lemma_text(word) in STAY_VERBS


def after_light_verb(sentence: Sentence, word: Word) -> bool:
    """Return True for the verb right after "go" / "come" ("go see", "go and see")."""
    position = word.id - 1
    while position >= 1 and sentence.word(position).text.lower() in _JOINERS:
        position -= 1
    return position >= 1 and lemma_text(sentence.word(position)) in LIGHT_VERBS


def _has_subject(sentence: Sentence, word: Word) -> bool:
    """Return True when someone other than the robot is the subject ("Mary is waiting")."""
    return any(
        c.deprel.startswith("nsubj") and c.text.lower() != "you"
        for c in sentence.children(word.id)
    )
