"""The command treebank: seeded robot commands, statements, questions and answers with
gold UD trees, written as CoNLL-U (train and dev come from different seeds).
"""

from __future__ import annotations

import random
from pathlib import Path

from chatbot.nlu.training.conllu import MultiwordToken, Row, TreeSentence, write_conllu
from chatbot.nlu.training.utterances import utterance
from chatbot.nlu.training.words import Node, punct

TRAIN_SEED = 20261213
DEV_SEED = 1213
TEST_SEED = 777


def to_sentence(words: list[Node], root: Node, end: str, sent_id: str,
                capitalise: bool) -> TreeSentence:
    """Return the CoNLL-U sentence of linked words, adding the end mark and the text."""
    if end:
        words = [*words, punct(end).attach(root, "punct")]
    ids = {id(w): i for i, w in enumerate(words, start=1)}
    if len(ids) != len(words):
        raise ValueError(f"{sent_id}: a word appears twice")
    root.head, root.deprel = None, "root"
    forms = [w.form for w in words]
    if capitalise and forms[0][0].islower():
        forms[0] = forms[0][0].upper() + forms[0][1:]
    rows: list[Row] = []
    multiword: list[MultiwordToken] = []
    text = ""
    index = 0
    while index < len(words):
        last = index
        while words[last].joined:
            last += 1
        surface = "".join(forms[index:last + 1])
        space_after = last + 1 < len(words) and not words[last + 1].no_space_before
        misc = "_" if space_after or last + 1 == len(words) else "SpaceAfter=No"
        if last > index:
            multiword.append(MultiwordToken(index + 1, last + 1, surface, misc))
        for position in range(index, last + 1):
            w = words[position]
            if w.head is None and w is not root:
                raise ValueError(f"{sent_id}: {w.form!r} has no head")
            head = 0 if w is root else ids[id(w.head)]
            row_misc = misc if last == index else "_"
            rows.append(Row(position + 1, forms[position], w.lemma, w.upos, w.xpos, w.feats,
                            head, w.deprel, row_misc))
        text += surface + (" " if space_after else "")
        index = last + 1
    return TreeSentence(sent_id, text.strip(), tuple(rows), tuple(multiword))


def generate(count: int, seed: int, prefix: str = "cmd") -> list[TreeSentence]:
    """Return ``count`` distinct utterances drawn with ``seed`` (same seed, same list)."""
    rng = random.Random(seed)
    sentences: list[TreeSentence] = []
    seen: set[str] = set()
    attempts = 0
    while len(sentences) < count:
        attempts += 1
        if attempts > count * 20:
            raise RuntimeError("the templates cannot produce that many distinct utterances")
        words, root, end = utterance(rng)
        capitalise = rng.random() < 0.6
        sentence = to_sentence(words, root, end, f"{prefix}-{seed}-{len(sentences) + 1}",
                               capitalise)
        if sentence.text.lower() in seen:
            continue
        seen.add(sentence.text.lower())
        sentences.append(sentence)
    return sentences


def write_splits(out_dir: Path, train: int = 3000, dev: int = 300) -> dict[str, Path]:
    """Write train and dev CoNLL-U files (dev without sentences seen in train)."""
    train_sentences = generate(train, TRAIN_SEED, "cmd-train")
    train_texts = {s.text.lower() for s in train_sentences}
    dev_sentences = [s for s in generate(dev * 2, DEV_SEED, "cmd-dev")
                     if s.text.lower() not in train_texts][:dev]
    paths = {"train": out_dir / "commands-train.conllu", "dev": out_dir / "commands-dev.conllu"}
    write_conllu(paths["train"], train_sentences)
    write_conllu(paths["dev"], dev_sentences)
    return paths
