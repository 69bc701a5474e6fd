"""The list of English words the spelling mender leaves alone (chatbot/nlu/spelling.py).

A word typed that is no word of the lexicon may be a slip ("fnid", "aple") or a real
word the robot has no use for ("mug", "pen", "cap"); only the first should be mended.
The list holds every word form seen at least twice in UD English EWT (once is as often
a typo of the web text as a word) and every word of the generated command treebank,
less the web text's own slips of the words every request is made of: a rare word that
is one of them with two neighbouring letters swapped ("teh", "adn").
Rebuild it with

    python -m chatbot.nlu.training.word_list [EWT folder]
"""

from __future__ import annotations

import sys
from collections import Counter
from pathlib import Path

from chatbot.nlu.spelling import FRAME_WORDS
from chatbot.nlu.training import vocab
from chatbot.nlu.training.driver import ewt_dir

WORD_LIST = Path(__file__).resolve().parents[1] / "english_words.txt"
MIN_SEEN = 2
RARE = 3
"""A word seen this often or less that swaps two letters of a frame word is a slip."""


def ewt_words(folder: Path) -> Counter[str]:
    """Return how often each alphabetic word form (lower case) occurs in EWT."""
    seen: Counter[str] = Counter()
    for conllu in sorted(folder.glob("*.conllu")):
        for line in conllu.read_text(encoding="utf-8").splitlines():
            columns = line.split("\t")
            if len(columns) < 2 or not columns[0].isdigit():
                continue  # comments, blank lines, multiword tokens and empty nodes
            word = columns[1].lower()
            if word.isalpha():
                seen[word] += 1
    return seen


def treebank_words() -> set[str]:
    """Return the words of the generated command treebank's vocabulary."""
    words: set[str] = set()
    for name in dir(vocab):
        value = getattr(vocab, name)
        for item in _flatten(value):
            words.update(part.lower() for part in item.split() if part.isalpha())
    return words


def _flatten(value: object) -> list[str]:
    if isinstance(value, str):
        return [value]
    if isinstance(value, dict):
        return [w for key in value for w in _flatten(key)]
    if isinstance(value, (tuple, list, set, frozenset)):
        return [w for item in value for w in _flatten(item)]
    return []


def build(folder: Path) -> list[str]:
    seen = ewt_words(folder)
    slips = {w for w, n in seen.items() if n <= RARE and _swaps_a_frame_word(w)}
    kept = {w for w, n in seen.items() if n >= MIN_SEEN} - slips
    return sorted(kept | treebank_words())


def _swaps_a_frame_word(word: str) -> bool:
    swaps = {word[:i] + word[i + 1] + word[i] + word[i + 2:] for i in range(len(word) - 1)}
    return bool(swaps & (FRAME_WORDS - {word}))


def main(argv: list[str]) -> int:
    folder = Path(argv[0]) if argv else ewt_dir()
    words = build(folder)
    WORD_LIST.write_text("\n".join(words) + "\n", encoding="utf-8")
    print(f"{len(words)} words written to {WORD_LIST}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
