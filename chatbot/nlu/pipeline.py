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
from functools import cache
from pathlib import Path
from typing import Any

from chatbot.nlu.parse import Parse, Sentence, Word
from kb.spawning import real_stdio, send_output_to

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


@contextlib.contextmanager
def full_unpickling(torch: Any, trusted: bool) -> Iterator[None]:
    """While a pipeline loads, let torch.load use pickle's C unpickler on ``trusted`` files.

    stanza loads every model with ``weights_only=True``: torch's own unpickler, written
    in Python, which refuses code in the file. It took 0.35-0.45 s of a 0.55-0.65 s load
    (measured, mostly the vocabularies). The models shipped in chatbot/nlu/models are
    part of this project, as trusted as its code, so for them the C unpickler does (0.2 s);
    a folder given with --models, or stanza's downloads, keep the safe one.
    """
    if not trusted:
        yield
        return
    safe_load = torch.load

    def load(*args: Any, **kwargs: Any) -> Any:
        kwargs["weights_only"] = False
        return safe_load(*args, **kwargs)

    torch.load = load
    try:
        yield
    finally:
        torch.load = safe_load


def _same_dir(one: Path, other: Path) -> bool:
    try:
        return one.resolve() == other.resolve()
    except OSError:
        return False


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
        shipped = not official and (models_dir is None or _same_dir(models_dir, MODELS_DIR))
        with optimizers_without_dynamo(), full_unpickling(torch, shipped):
            pipeline, source = _pipeline(stanza, models_dir, official)
        # the first call builds lazy state; pay for it here, not on the user's first turn
        pipeline("Warm up.")
    return Parser(pipeline, time.perf_counter() - started, source)


@cache
def shipped_parser() -> Parser:
    """Return a Parser on the shipped models, loaded once a process: the one-shot
    commands read each line with it (`semplan plan --jsonl` loaded them once a line)."""
    return load_parser()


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


LOAD_TIMEOUT_S = 300.0
"""How long a parse waits for the child's models before it says they did not load."""


class ParserError(RuntimeError):
    """The parser's child process could not load the models or has gone away."""


class ParserProcess:
    """A Parser whose stanza pipeline loads and runs in a child process.

    Importing torch and stanza and loading the five models is 3-5 s of CPU that holds
    the GIL. In the chat's own process it slowed the screen and everything loading beside
    it (the recording, the planner, the house); in a child started at launch it loads on
    the other core meanwhile, and the chat process never imports torch. ``parse`` sends
    the text down a pipe and waits for the Parse (under a millisecond on top of the
    parse); before the models are in, it waits for them first.
    """

    def __init__(self, models_dir: Path | None = None, *, output: Path | None = None) -> None:
        """``output``: the file the child's prints go to (None: this process's stderr)."""
        import multiprocessing as mp
        import threading

        context = mp.get_context("spawn")  # fork would copy the parent's threads' locks
        self._connection, child_end = context.Pipe()
        self._lock = threading.Lock()
        self._output = output
        self._error: BaseException | None = None
        self._loaded = False
        self.load_seconds = 0.0
        self.source = ""
        self._process = context.Process(
            target=_serve_parses,
            args=(models_dir, child_end, output),
            name="semplan-parser",
            daemon=True,
        )
        with real_stdio():
            self._process.start()
        child_end.close()  # so recv() sees EOF when the child dies

    def wait_loaded(self, timeout_s: float = LOAD_TIMEOUT_S) -> None:
        """Return once the models are loaded; raise why they could not be."""
        with self._lock:
            self._wait_loaded(timeout_s)

    def parse(self, text: str) -> Parse:
        """Return the UD parse of one utterance, as Parser.parse does in this process."""
        with self._lock:
            self._wait_loaded(LOAD_TIMEOUT_S)
            try:
                self._connection.send(text)
                kind, payload = self._connection.recv()
            except (EOFError, OSError):
                self._error = ParserError(f"the parser process ended{self._where()}")
                raise self._error from None
        if kind == "error":
            raise payload
        parse: Parse = payload
        return parse

    def close(self) -> None:
        """End the child (at once if it is in the middle of loading or parsing)."""
        # still loading (it reads no pipe then) or parsing: killed below, at once
        if self._loaded and self._lock.acquire(blocking=False):
            try:
                with contextlib.suppress(OSError, ValueError):
                    self._connection.send(None)
            finally:
                self._lock.release()
            self._process.join(timeout=2.0)
        if self._process.is_alive():
            self._process.kill()
            self._process.join(timeout=5.0)
        self._connection.close()

    def _wait_loaded(self, timeout_s: float) -> None:
        if self._error is not None:
            raise self._error
        if self._loaded:
            return
        try:
            if not self._connection.poll(timeout_s):
                raise ParserError(f"the language models did not load within {timeout_s:g} s")
            kind, payload = self._connection.recv()
        except (EOFError, OSError):
            self._error = ParserError(
                f"the parser process ended while loading the models{self._where()}"
            )
            raise self._error from None
        if kind == "error":
            self._error = payload
            raise payload
        self.load_seconds, self.source = payload
        self._loaded = True

    def _where(self) -> str:
        return "" if self._output is None else f" (its messages are in {self._output})"


def _serve_parses(models_dir: Path | None, connection: Any, output: Path | None) -> None:
    """The child: load the models, say so, then parse each text sent until None."""
    send_output_to(output)
    from chatbot.nlu.deferred_imports import PARSER_DEFERRED, defer_imports

    defer_imports(PARSER_DEFERRED)  # this process only parses: 0.6-0.9 s of imports less
    try:
        parser = load_parser(models_dir)
    except Exception as error:
        connection.send(("error", _picklable(error)))
        return
    connection.send(("loaded", (parser.load_seconds, parser.source)))
    while True:
        try:
            text = connection.recv()
        except (EOFError, OSError):
            return  # the chat went away
        if text is None:
            return
        try:
            reply: tuple[str, object] = ("parse", parser.parse(text))
        except Exception as error:
            reply = ("error", _picklable(error))
        connection.send(reply)


def _picklable(error: Exception) -> Exception:
    """Return ``error`` if it can cross the pipe, else a RuntimeError with its words."""
    import pickle

    try:
        pickle.loads(pickle.dumps(error))
    except Exception:
        return RuntimeError(f"{type(error).__name__}: {error}")
    return error


