"""CoNLL-U text -> Parse, for hand-made parses in tests and labelled data.

Multiword token lines ("3-4 Mary's") and empty nodes ("8.1") are skipped: a Parse
holds syntactic words only, as the pipeline produces them.
"""

from __future__ import annotations

import re

from chatbot.nlu.parse import Parse, Sentence, Word


class ConlluError(ValueError):
    """CoNLL-U text that cannot be read; the message names the line."""


def parse_from_conllu(conllu: str, text: str | None = None) -> Parse:
    """Return the Parse of one or more CoNLL-U sentences; ``text`` defaults to their words."""
    sentences: list[Sentence] = []
    words: list[Word] = []
    texts: list[str] = []
    for number, raw in enumerate([*conllu.splitlines(), ""], start=1):
        line = raw.strip()
        if not line:
            if words:
                sentences.append(Sentence(tuple(words)))
                words = []
            continue
        if line.startswith("#"):
            if line.startswith("# text = "):
                texts.append(line.removeprefix("# text = "))
            continue
        words.extend(_word(line, number, len(words)))
    if text is None:
        text = " ".join(texts) or " ".join(w.text for s in sentences for w in s.words)
    return Parse(text=text, sentences=tuple(sentences))


def _word(line: str, number: int, seen: int) -> list[Word]:
    cols = line.split("\t") if "\t" in line else line.split()
    if len(cols) < 8:
        raise ConlluError(f"line {number}: expected 10 columns, got {len(cols)}: {line!r}")
    if "-" in cols[0] or "." in cols[0]:
        return []
    try:
        word_id, head = int(cols[0]), int(cols[6])
    except ValueError:
        raise ConlluError(f"line {number}: id and head must be numbers: {line!r}") from None
    if word_id != seen + 1:
        raise ConlluError(f"line {number}: word ids must count up from 1, got {word_id}")
    return [Word(word_id, cols[1], cols[2], cols[3], cols[4], cols[5], head, cols[7])]


class ParseTable:
    """A parser that knows a fixed set of sentences: gold parses keyed by their text."""

    def __init__(self, parses: dict[str, Parse]) -> None:
        self.parses = parses
        self._plain: dict[str, Parse] | None = None

    @staticmethod
    def from_conllu(conllu: str) -> ParseTable:
        """Return the table of a CoNLL-U text; each sentence is keyed by its "# text"."""
        table: dict[str, Parse] = {}
        for block in conllu.strip().split("\n\n"):
            parse = parse_from_conllu(block)
            if parse.sentences:
                table[parse.text] = parse
        return ParseTable(table)

    def parse(self, text: str) -> Parse:
        """Return the gold parse of ``text``; KeyError names a sentence the table lacks.

        The understander hands the parser a sentence in plain words (idioms.py: "robot,
        please fetch me a beer" as "please fetch me a beer"): a text the table lacks is
        looked up as the plain words of each of its sentences too."""
        if text in self.parses:
            return self.parses[text]
        if self._plain is None:
            from chatbot.nlu.idioms import in_plain_words

            self._plain = {_words(in_plain_words(t)): p for t, p in self.parses.items()}
        found = self._plain.get(_words(text))
        if found is None:
            raise KeyError(f"no gold parse for {text!r}")
        return found


def _words(text: str) -> str:
    return " ".join(re.findall(r"[a-z0-9']+", text.lower()))
