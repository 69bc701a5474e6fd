"""The only place that builds a stanza Pipeline: text in, a UD Parse out.

By default the project's own English models in chatbot/nlu/models/ are loaded, offline:
no download is ever attempted (download_method=None) and no network is touched.
``official=True`` instead loads stanza's official English models, downloading them from
stanza's hub on first use; it needs network access and is meant for users who have it.

Sentence splitting: the shipped tokenizer was trained on EWT plus chat-sized paragraphs
of commands, so "Grasp a cup. Go to the kitchen." gives two sentences while "Bring me a
coke" stays one even with its verb capitalised; a line break always ends a sentence.
"""

from __future__ import annotations

import contextlib
import logging
import os
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from chatbot.nlu.parse import Parse, Sentence, Word

MODELS_DIR = Path(__file__).resolve().parent / "models"
PROCESSORS = "tokenize,mwt,pos,lemma,depparse"
MODEL_FILES = {
    "tokenize": "en_tokenizer.pt",
    "mwt": "en_mwt.pt",
    "pos": "en_tagger.pt",
    "lemma": "en_lemmatizer.pt",
    "depparse": "en_parser.pt",
}


class ModelsMissingError(FileNotFoundError):
    """The shipped model files are not where the loader looks for them."""


@contextlib.contextmanager
def stdout_to_stderr() -> Iterator[None]:
    """Send everything written to stdout, by Python or C code, to stderr meanwhile.

    JSON commands must print only JSON on stdout; torch and stanza may print on load.
    """
    sys.stdout.flush()
    saved = os.dup(1)
    try:
        os.dup2(2, 1)
        with contextlib.redirect_stdout(sys.stderr):
            yield
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(saved)


@dataclass(frozen=True)
class Parser:
    """A loaded pipeline; ``parse`` is safe to call repeatedly (one call at a time)."""

    pipeline: Any
    load_seconds: float
    source: str

    def parse(self, text: str) -> Parse:
        """Return the UD parse of one utterance; empty text gives no sentences."""
        if not text.strip():
            return Parse(text=text, sentences=())
        # a line break ends a sentence: stanza reads a blank line as a paragraph break
        document = restore_long_tokens(
            self.pipeline("\n\n".join(line for line in text.splitlines() if line.strip())))
        return Parse(text=text, sentences=tuple(_sentence(s) for s in document.sentences))


def restore_long_tokens(document: Any) -> Any:
    """Put back the text of tokens the tokenizer wrote as "<UNK>" (very long ones, URLs).

    stanza's tokenizer replaces the text of a token longer than it handles with "<UNK>";
    the characters are still in the input at the token's offsets.
    """
    for sentence in document.sentences:
        for token in sentence.tokens:
            if token.text == "<UNK>" and len(token.words) == 1 and token.start_char is not None:
                original = document.text[token.start_char:token.end_char]
                token.text = original
                token.words[0].text = original
    return document


def _sentence(sentence: Any) -> Sentence:
    return Sentence(words=tuple(
        Word(id=int(w.id), text=w.text, lemma=w.lemma or w.text, upos=w.upos or "X",
             xpos=w.xpos or "_", feats=w.feats or "_", head=int(w.head or 0),
             deprel=w.deprel or "dep")
        for w in sentence.words
    ))


def model_paths(models_dir: Path) -> dict[str, Path]:
    """Return the file of each processor's model, raising if one is missing."""
    paths = {name: models_dir / file for name, file in MODEL_FILES.items()}
    missing = [str(p) for p in paths.values() if not p.is_file()]
    if missing or not (models_dir / "resources.json").is_file():
        raise ModelsMissingError(
            f"stanza models missing in {models_dir}: {missing or ['resources.json']}; "
            "rebuild them with `semplan models train`")
    return paths


@contextlib.contextmanager
def optimizers_without_dynamo() -> Iterator[None]:
    """Let torch make optimizers without importing torch._dynamo, while a pipeline loads.

    stanza's trainers make Adam optimizers even to parse, and the first one torch makes
    imports torch._dynamo, to mark ``Optimizer.add_param_group`` as never compiled:
    2-4 s of a 5 s load on this machine (cProfile). Nothing is compiled here, so while
    the pipeline loads the method is its own "compiled-off" version (torch 2.13 caches
    it in ``__dynamo_disable``); afterwards torch goes back to its own way.
    """
    import torch

    method = getattr(torch.optim.Optimizer.add_param_group, "__wrapped__", None)
    if method is None or getattr(method, "__dynamo_disable", None) is not None:
        yield
        return
    method.__dynamo_disable = method
    try:
        yield
    finally:
        del method.__dynamo_disable


def load_parser(models_dir: Path | None = None, official: bool = False) -> Parser:
    """Return a Parser on the shipped models (offline), or on stanza's official ones.

    ``models_dir`` defaults to chatbot/nlu/models; it must hold the five model files and
    a resources.json (stanza requires one even offline; ours holds ``{}``).
    ``official=True`` ignores ``models_dir`` and uses stanza.Pipeline("en"), which
    downloads the official models into stanza's own folder when they are missing.
    Loading sets torch to one intra-op thread for the whole process (see below).
    """
    started = time.perf_counter()
    with stdout_to_stderr():
        import stanza
        import torch

        # short utterances on small models gain nothing from intra-op threads, and on a
        # busy machine extra threads made each parse 3-6x slower (measured: 150-320 ms
        # with one thread, 400-2000 ms with two, on 2 loaded cores)
        torch.set_num_threads(1)
        logging.getLogger("stanza").setLevel(logging.WARNING)
        with optimizers_without_dynamo():
            pipeline, source = _pipeline(stanza, models_dir, official)
        # the first call builds lazy state; pay for it here, not on the user's first turn
        pipeline("Warm up.")
    return Parser(pipeline, time.perf_counter() - started, source)


def _pipeline(stanza: Any, models_dir: Path | None, official: bool) -> tuple[Any, str]:
    """Return a stanza Pipeline and where its models come from."""
    if official:
        pipeline = stanza.Pipeline(
            "en", processors=PROCESSORS, use_gpu=False, logging_level="WARN"
        )
        return pipeline, "stanza official English models"
    directory = models_dir or MODELS_DIR
    paths = model_paths(directory)
    pipeline = stanza.Pipeline(
        lang="en", processors=PROCESSORS, dir=str(directory),
        allow_unknown_language=True, download_method=None, use_gpu=False,
        # ERROR: our resources.json is empty on purpose, so stanza would warn on every
        # load that English is an "unsupported language"
        logging_level="ERROR",
        **{f"{name}_model_path": str(path) for name, path in paths.items()},
    )
    return pipeline, str(directory)
