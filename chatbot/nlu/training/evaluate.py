"""Score the models: UPOS, UAS, LAS on EWT dev and on the command dev set.

Two settings: ``raw`` runs the whole pipeline on each sentence's text (tokenizer
included, scored with the CoNLL 2018 aligner), ``gold`` gives the tagger and parser the
gold words.  On commands it also counts whole trees: every word, head and label right.
"""

from __future__ import annotations

import tempfile
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from chatbot.nlu.pipeline import model_paths, restore_long_tokens, stdout_to_stderr
from chatbot.nlu.training.conllu import TreeSentence, read_conllu, write_conllu


class EvaluationError(ValueError):
    """The pipeline's words could not be aligned with the gold text."""


@dataclass(frozen=True)
class Scores:
    """Scores in percent; ``whole_trees`` is the share of sentences parsed exactly."""

    treebank: str
    setting: str
    sentences: int
    upos: float
    uas: float
    las: float
    tokens_f1: float
    whole_trees: float

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)


def build_pipeline(models_dir: Path, gold_words: bool) -> Any:
    """Return a stanza pipeline on the given models; with gold words it skips tokenizing."""
    with stdout_to_stderr():
        import stanza
        import torch

        torch.set_num_threads(1)  # as in load_parser: faster on a small busy machine
        paths = model_paths(models_dir)
        options: dict[str, Any] = {f"{n}_model_path": str(p) for n, p in paths.items()}
        processors = "tokenize,mwt,pos,lemma,depparse"
        if gold_words:
            processors = "tokenize,pos,lemma,depparse"
            options.pop("mwt_model_path")
            options["tokenize_pretokenized"] = True
        return stanza.Pipeline(lang="en", processors=processors, dir=str(models_dir),
                               allow_unknown_language=True, download_method=None,
                               use_gpu=False, logging_level="WARN", **options)


def score(pipeline: Any, gold: Sequence[TreeSentence], treebank: str,
          gold_words: bool) -> Scores:
    """Run the pipeline on the gold sentences and compare (CoNLL 2018 alignment)."""
    from stanza.models.common.utils import UDError, ud_scores
    from stanza.utils.conll import CoNLL

    if gold_words:
        document = pipeline([[r.form for r in s.rows] for s in gold])
    else:
        # one paragraph per sentence, as chat input arrives one utterance at a time
        document = restore_long_tokens(pipeline("\n\n".join(s.text for s in gold)))
    with tempfile.TemporaryDirectory() as tmp:
        gold_path, system_path = Path(tmp) / "gold.conllu", Path(tmp) / "system.conllu"
        write_conllu(gold_path, gold)
        CoNLL.write_doc2conll(document, str(system_path))
        try:
            result = ud_scores(str(gold_path), str(system_path))
        except UDError as error:
            raise EvaluationError(f"{treebank}: cannot align the output: {error}") from error
    return Scores(treebank, "gold words" if gold_words else "raw text", len(gold),
                  round(100 * result["UPOS"].f1, 2), round(100 * result["UAS"].f1, 2),
                  round(100 * result["LAS"].f1, 2), round(100 * result["Tokens"].f1, 2),
                  round(100 * whole_tree_share(document, gold, gold_words), 2))


def whole_tree_share(document: Any, gold: Sequence[TreeSentence], gold_words: bool) -> float:
    """Return the share of gold sentences whose words, heads and labels all came out right."""
    predicted = _words_per_gold_sentence(document, gold, gold_words)
    right = sum(
        [(r.form, r.head, r.deprel) for r in sentence.rows] == words
        for sentence, words in zip(gold, predicted, strict=True)
    )
    return right / len(gold) if gold else 0.0


def _words_per_gold_sentence(document: Any, gold: Sequence[TreeSentence],
                             gold_words: bool) -> list[list[tuple[str, int, str]]]:
    """Group predicted words by the gold sentence they came from.

    Raw text was one paragraph per gold sentence, so a predicted sentence belongs to the
    paragraph its first character falls in; heads are renumbered across the paragraph.
    """
    if gold_words:
        return [[(w.text, w.head, w.deprel) for w in s.words] for s in document.sentences]
    starts, offset = [], 0
    for sentence in gold:
        starts.append(offset)
        offset += len(sentence.text) + 2
    grouped: list[list[tuple[str, int, str]]] = [[] for _ in gold]
    index = 0
    for predicted in document.sentences:
        start = predicted.tokens[0].start_char
        while index + 1 < len(starts) and start >= starts[index + 1]:
            index += 1
        shift = len(grouped[index])
        grouped[index] += [(w.text, w.head + shift if w.head else 0, w.deprel)
                           for w in predicted.words]
    return grouped


def evaluate(models_dir: Path, treebanks: dict[str, Path], limit: int | None = None
             ) -> list[Scores]:
    """Return raw-text and gold-word scores for each named CoNLL-U file."""
    results = []
    for gold_words in (False, True):
        pipeline = build_pipeline(models_dir, gold_words)
        for name, path in treebanks.items():
            sentences = read_conllu(path)[:limit] if limit else read_conllu(path)
            with stdout_to_stderr():
                results.append(score(pipeline, sentences, name, gold_words))
    return results
