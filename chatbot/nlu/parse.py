"""Universal Dependencies parses as plain data (no stanza types leave chatbot/nlu)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Word:
    """One syntactic word of a UD parse; ``head`` is 0 for the root, ids start at 1."""

    id: int
    text: str
    lemma: str
    upos: str
    xpos: str
    feats: str
    head: int
    deprel: str


@dataclass(frozen=True)
class Sentence:
    words: tuple[Word, ...]

    def word(self, word_id: int) -> Word:
        """Return the word with this 1-based id."""
        return self.words[word_id - 1]

    def children(self, word_id: int) -> tuple[Word, ...]:
        """Return the dependents of a word in sentence order."""
        return tuple(w for w in self.words if w.head == word_id)

    def root(self) -> Word | None:
        """Return the root word, or None for an empty sentence."""
        return next((w for w in self.words if w.head == 0), None)


@dataclass(frozen=True)
class Parse:
    """The parse of one utterance: one or more sentences."""

    text: str
    sentences: tuple[Sentence, ...]
