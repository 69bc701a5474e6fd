"""Run stanza's trainers as subprocesses, one thread each, with their logs in files.

Every model is trained from the UD English EWT files plus the generated command
treebank, from scratch, so that no model depends on a download or an earlier run.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from chatbot.nlu.training import treebank
from chatbot.nlu.training.conllu import read_conllu, write_conllu

EWT_DIR = Path(__file__).resolve().parents[3] / "shared" / "data" / "ud_english_ewt"
SHARED_EWT_DIR = Path("/work/shared/data/ud_english_ewt")
MODEL_FILES = {
    "tokenize": "en_tokenizer.pt",
    "mwt": "en_mwt.pt",
    "pos": "en_tagger.pt",
    "lemma": "en_lemmatizer.pt",
    "depparse": "en_parser.pt",
}
# the command treebank is small next to EWT; listing it twice weights it up
COMMAND_WEIGHT = 2
SELECTION_EWT_SENTENCES = 700
STEP_LINE = re.compile(r"step (\d+)(?:/(\d+))?")


@dataclass(frozen=True)
class Settings:
    """What a training run may change; the defaults rebuild the shipped models."""

    work_dir: Path
    tagger_steps: int = 3000
    parser_steps: int = 3000
    tokenizer_steps: int = 1500
    eval_interval: int = 100
    seed: int = 1234


def ewt_dir() -> Path:
    for candidate in (SHARED_EWT_DIR, EWT_DIR):
        if (candidate / "en_ewt-ud-train.conllu").exists():
            return candidate
    raise FileNotFoundError("UD English EWT not found under /work/shared/data/ud_english_ewt")


@dataclass(frozen=True)
class DataFiles:
    train: Path
    dev: Path
    commands_train: Path
    commands_dev: Path
    ewt_train: Path
    ewt_dev: Path


def prepare_data(work_dir: Path) -> DataFiles:
    """Write the command treebank and the EWT + commands files the trainers read."""
    data = work_dir / "data"
    splits = treebank.write_splits(data)
    ewt = ewt_dir()
    ewt_train = read_conllu(ewt / "en_ewt-ud-train.conllu")
    ewt_dev = read_conllu(ewt / "en_ewt-ud-dev.conllu")
    commands_train = read_conllu(splits["train"])
    commands_dev = read_conllu(splits["dev"])
    write_conllu(data / "train.conllu", ewt_train + commands_train * COMMAND_WEIGHT)
    # the trainers pick their best checkpoint on this set; a part of EWT dev keeps each
    # evaluation short on a busy 2-core machine (the full dev sets are scored afterwards)
    write_conllu(data / "dev.conllu", ewt_dev[:SELECTION_EWT_SENTENCES] + commands_dev)
    return DataFiles(
        data / "train.conllu",
        data / "dev.conllu",
        splits["train"],
        splits["dev"],
        ewt / "en_ewt-ud-train.conllu",
        ewt / "en_ewt-ud-dev.conllu",
    )


def prepare_tokenizer_data(files: DataFiles, work_dir: Path) -> dict[str, Path]:
    """Write raw text and character labels for the tokenizer (train and dev)."""
    # stanza's own converters: raw text from CoNLL-U, then per-character labels
    from stanza.utils.datasets import prepare_tokenizer_data as labels
    from stanza.utils.datasets.conllu_to_text import convert_text

    out: dict[str, Path] = {}
    ewt = {"train": files.ewt_train, "dev": files.ewt_dev}
    commands = {"train": [files.commands_train] * COMMAND_WEIGHT, "dev": [files.commands_dev]}
    for split in ("train", "dev"):
        txt = work_dir / "data" / f"tokenize-{split}.txt"
        label = work_dir / "data" / f"tokenize-{split}.toklabels"
        mwt = work_dir / "data" / f"tokenize-{split}-mwt.json"
        # the original EWT file keeps its newdoc / newpar marks, which make paragraphs
        grouped = work_dir / "data" / f"tokenize-{split}.conllu"
        grouped.write_text(
            ewt[split].read_text(encoding="utf-8")
            + "".join(tokenizer_paragraphs(path) for path in commands[split]),
            encoding="utf-8",
        )
        convert_text(str(grouped), str(txt))
        labels.main([str(txt), str(grouped), "-o", str(label), "-m", str(mwt)])
        out[f"{split}_txt"], out[f"{split}_labels"], out[f"{split}_conllu"] = txt, label, grouped
        out[f"{split}_mwt"] = mwt
    return out


def tokenizer_paragraphs(conllu: Path) -> str:
    """Return a CoNLL-U file's text with each command a paragraph of 1-3 sentences.

    Chat input is short: the tokenizer must learn that "Grasp a cup. Go to the kitchen."
    is two sentences and that a command ends where its line ends.
    """
    result: list[str] = []
    previous_text = ""
    blocks = conllu.read_text(encoding="utf-8").strip().split("\n\n")
    for count, block in enumerate(blocks):
        text = next(
            (
                line.removeprefix("# text = ")
                for line in block.splitlines()
                if line.startswith("# text = ")
            ),
            "",
        )
        # a sentence joins the one before only after a full stop, never run-on
        joins = count % 3 == 1 and previous_text.endswith((".", "!", "?"))
        result.append(block + "\n\n" if joins else "# newpar\n" + block + "\n\n")
        previous_text = text
    return "".join(result)


# Sizes are compact so that the five models stay well under 60 MB together.
TAGGER_OPTIONS = {
    "word_cutoff": 2, "hidden_dim": 128, "char_hidden_dim": 100, "batch_size": 50,
    # small biaffine classifiers: their backward pass dominated the step time
    # (py-spy: 86% of it in backward); 100/50/32 ran 2-3x faster than 200/100/50
    "deep_biaff_hidden_dim": 100, "composite_deep_biaff_hidden_dim": 50, "tag_emb_dim": 32,
    "max_steps_before_stop": 1500,
}
PARSER_OPTIONS = {
    "word_cutoff": 2, "hidden_dim": 128, "num_layers": 2, "char_hidden_dim": 64,
    "deep_biaff_hidden_dim": 128, "deep_biaff_output_dim": 64, "optim": "adam", "lr": 3e-3,
    "batch_size": 1500, "max_steps_before_stop": 1500,
}


def options(values: dict[str, object]) -> list[str]:
    """Return ``{"hidden_dim": 128}`` as ``["--hidden_dim", "128"]``."""
    return [item for key, value in values.items() for item in (f"--{key}", str(value))]


def trainer_command(model: str, files: DataFiles, tok: dict[str, Path] | None,
                    settings: Settings) -> list[str]:
    """Return the argument list that trains ``model`` into ``work_dir/models``."""
    models = settings.work_dir / "models"
    save = options({"save_dir": models, "save_name": MODEL_FILES[model], "seed": settings.seed})
    common = [*options({"lang": "en", "shorthand": "en_semplan"}), *save]
    data = options({"train_file": files.train, "eval_file": files.dev,
                    "output_file": models / f"{model}-dev-pred.conllu"})
    if model == "tokenize":
        if tok is None:
            raise ValueError("the tokenizer needs its prepared text and label files")
        return [*_module("tokenizer"), *options({
            "txt_file": tok["train_txt"], "label_file": tok["train_labels"],
            "dev_txt_file": tok["dev_txt"], "dev_label_file": tok["dev_labels"],
            "dev_conll_gold": tok["dev_conllu"], "mwt_json_file": tok["dev_mwt"],
            "conll_file": models / "tokenize-dev-pred.conllu",
            "steps": settings.tokenizer_steps, "eval_steps": 250}), *common]
    if model == "mwt":
        # two epochs already reach 99.9 F1 on dev; more only costs time
        return [*_module("mwt_expander"), *data, *options({"gold_file": files.dev,
                                                           "num_epoch": 4}), *common]
    if model == "lemma":
        # the lemmatizer takes no --lang
        return [*_module("lemmatizer"), *data, "--dict_only",
                *options({"shorthand": "en_semplan"}), *save]
    if model == "pos":
        return [*_module("tagger"), *data, "--no_pretrain", "--fix_eval_interval",
                *options({**TAGGER_OPTIONS, "max_steps": settings.tagger_steps,
                          "eval_interval": settings.eval_interval}), *common]
    if model == "depparse":
        return [*_module("parser"), *data, "--no_pretrain", "--no_second_optim",
                "--no_checkpoint",
                *options({**PARSER_OPTIONS, "max_steps": settings.parser_steps,
                          "eval_interval": settings.eval_interval}), *common]
    raise ValueError(f"unknown model {model}")


def _module(name: str) -> list[str]:
    return [sys.executable, "-m", f"stanza.models.{name}"]


def run_trainer(
    command: list[str], log: Path, progress: Callable[[str], None] = lambda _: None
) -> int:
    """Run one trainer with one thread, writing its output to ``log``; return its status."""
    env = {**os.environ, "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    log.parent.mkdir(parents=True, exist_ok=True)
    started = time.monotonic()
    with log.open("w", encoding="utf-8") as sink:
        process = subprocess.Popen(
            command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env, text=True
        )
        assert process.stdout is not None
        for line in process.stdout:
            sink.write(line)
            sink.flush()
            if STEP_LINE.search(line) or "score" in line.lower() or "saved" in line.lower():
                progress(f"[{time.monotonic() - started:6.0f}s] {line.strip()}")
        return process.wait()
