"""Rebuild every shipped model from the data: prepare, train, install.

The tagger and the parser are the long jobs, so they run beside each other while the
tokenizer, the MWT expander and the lemmatizer run one after the other on a third lane.
"""

from __future__ import annotations

import json
import shutil
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from chatbot.nlu.pipeline import MODEL_FILES
from chatbot.nlu.training import driver

Progress = Callable[[str], None]
# keys a stanza checkpoint may carry that only training needs
TRAINING_ONLY_KEYS = ("optimizer", "optimizer_state_dict", "scheduler", "scaler")


@dataclass(frozen=True)
class TrainResult:
    model: str
    exit_code: int
    log: Path


def train_all(settings: driver.Settings, progress: Progress,
              models: Sequence[str] = tuple(MODEL_FILES)) -> list[TrainResult]:
    """Train the named models into ``settings.work_dir/models``; return each exit code."""
    progress("writing the command treebank and the training files")
    files = driver.prepare_data(settings.work_dir)
    tok = driver.prepare_tokenizer_data(files, settings.work_dir) if "tokenize" in models \
        else None

    def run(model: str) -> TrainResult:
        log = settings.work_dir / "logs" / f"{model}.log"
        command = driver.trainer_command(model, files, tok, settings)
        progress(f"{model}: training, log in {log}")
        code = driver.run_trainer(command, log, lambda line: progress(f"{model}: {line}"))
        progress(f"{model}: finished with exit code {code}")
        return TrainResult(model, code, log)

    def quick_lane() -> list[TrainResult]:
        return [run(m) for m in ("tokenize", "mwt", "lemma") if m in models]

    with ThreadPoolExecutor(max_workers=3) as pool:
        long_jobs = [pool.submit(run, m) for m in ("pos", "depparse") if m in models]
        quick = pool.submit(quick_lane)
        results = quick.result() + [job.result() for job in long_jobs]
    return results


def install(work_models: Path, out_dir: Path, progress: Progress) -> dict[str, int]:
    """Copy the trained models to ``out_dir`` without training-only state; return sizes."""
    import torch

    out_dir.mkdir(parents=True, exist_ok=True)
    sizes: dict[str, int] = {}
    for file in MODEL_FILES.values():
        source, target = work_models / file, out_dir / file
        checkpoint = torch.load(source, map_location="cpu", weights_only=False)
        dropped = [k for k in TRAINING_ONLY_KEYS
                   if isinstance(checkpoint, dict) and k in checkpoint]
        if dropped:
            for key in dropped:
                del checkpoint[key]
            torch.save(checkpoint, target, _use_new_zipfile_serialization=False)
        else:
            shutil.copyfile(source, target)
        sizes[file] = target.stat().st_size
        progress(f"installed {target} ({sizes[file] / 1e6:.1f} MB, dropped {dropped or 'nothing'})")
    # stanza insists on a resources file even when every model path is given
    (out_dir / "resources.json").write_text(json.dumps({}) + "\n", encoding="utf-8")
    return sizes
