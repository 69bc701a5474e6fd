"""`semplan models`: rebuild the shipped English stanza models, or check their scores.

semplan models train [--steps N] [--tagger-steps N] [--parser-steps N] ...
semplan models check [--json] [--limit N] [--models-dir DIR]
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

from chatbot.nlu.pipeline import MODEL_FILES, MODELS_DIR

# git-ignored scratch space for data, logs and checkpoints, at the repository root
DEFAULT_WORK_DIR = Path(__file__).resolve().parents[2] / "work" / "train"
HANDWRITTEN_COMMANDS = Path(__file__).resolve().parents[2] / "benchmarks" / "data" / (
    "commands_gold.conllu")


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    parser = subparsers.add_parser("models", help="train or check the offline NLP models")
    actions = parser.add_subparsers(dest="models_action", metavar="ACTION", required=True)

    train = actions.add_parser("train", help="rebuild all models from UD EWT + commands")
    train.add_argument(
        "--steps",
        type=int,
        default=None,
        help="training steps of both tagger and parser (default 3000)",
    )
    train.add_argument("--tagger-steps", type=int, default=None)
    train.add_argument("--parser-steps", type=int, default=None)
    train.add_argument("--tokenizer-steps", type=int, default=1500)
    train.add_argument(
        "--only",
        nargs="+",
        choices=tuple(MODEL_FILES),
        default=None,
        help="train only these models (the others must already be built)",
    )
    train.add_argument(
        "--work-dir",
        type=Path,
        default=DEFAULT_WORK_DIR,
        help="where data, logs and checkpoints go (default work/train)",
    )
    train.add_argument(
        "--out", type=Path, default=MODELS_DIR, help="where the finished models are installed"
    )
    train.set_defaults(run=run_train)

    check = actions.add_parser(
        "check", help="print UPOS, UAS, LAS on EWT dev, the command dev set and the "
        "hand-written benchmark commands (benchmarks/data/commands_gold.conllu)")
    check.add_argument("--json", action="store_true", help="print the scores as JSON")
    check.add_argument(
        "--limit", type=int, default=None, help="score only the first N sentences of each dev set"
    )
    check.add_argument("--models-dir", type=Path, default=MODELS_DIR)
    check.add_argument(
        "--work-dir",
        type=Path,
        default=DEFAULT_WORK_DIR,
        help="where the command dev set is written",
    )
    check.set_defaults(run=run_check)


def _progress(line: str) -> None:
    print(line, file=sys.stderr, flush=True)


def run_train(args: argparse.Namespace) -> int:
    from chatbot.nlu.training import build, driver

    steps = args.steps or 3000
    settings = driver.Settings(
        work_dir=args.work_dir,
        tagger_steps=args.tagger_steps or steps,
        parser_steps=args.parser_steps or steps,
        tokenizer_steps=args.tokenizer_steps,
    )
    results = build.train_all(settings, _progress, tuple(args.only or MODEL_FILES))
    failed = [r.model for r in results if r.exit_code != 0]
    if failed:
        _progress(f"training failed for {', '.join(failed)}; see the logs in {args.work_dir}")
        return 1
    sizes = build.install(args.work_dir / "models", args.out, _progress)
    _progress(f"models installed in {args.out}: {sum(sizes.values()) / 1e6:.1f} MB in all")
    return 0


def run_check(args: argparse.Namespace) -> int:
    from chatbot.nlu.pipeline import ModelsMissingError
    from chatbot.nlu.training import driver, evaluate, treebank

    try:
        with tempfile.TemporaryDirectory() as tmp:
            dev_sets = {
                "ewt-dev": driver.ewt_dir() / "en_ewt-ud-dev.conllu",
                "commands-dev": treebank.write_splits(Path(tmp))["dev"],
            }
            # commands written by hand for the NLU benchmark: not from our templates
            if HANDWRITTEN_COMMANDS.is_file():
                dev_sets["handwritten"] = HANDWRITTEN_COMMANDS
            results = evaluate.evaluate(args.models_dir, dev_sets, args.limit)
    except (ModelsMissingError, FileNotFoundError, ValueError) as error:
        if args.json:
            print(json.dumps({"error": str(error)}))
        else:
            print(f"error: {error}", file=sys.stderr)
        return 1
    if args.json:
        print(json.dumps({"scores": [r.as_dict() for r in results]}, indent=2))
        return 0
    print(
        f"{'treebank':<14}{'setting':<12}{'n':>6}{'UPOS':>8}{'UAS':>8}{'LAS':>8}"
        f"{'tokens':>8}{'trees':>8}"
    )
    for r in results:
        print(
            f"{r.treebank:<14}{r.setting:<12}{r.sentences:>6}{r.upos:>8.2f}{r.uas:>8.2f}"
            f"{r.las:>8.2f}{r.tokens_f1:>8.2f}{r.whole_trees:>8.2f}"
        )
    return 0
