"""The labelled benchmark data is well formed and big enough."""

from __future__ import annotations

import importlib.util
import json
import sys
from pathlib import Path

import pytest

from kb.frames import frames_from_json

DATA = Path(__file__).resolve().parents[2] / "benchmarks" / "data"


def _rows(name: str) -> list[dict[str, object]]:
    return [json.loads(x) for x in (DATA / name).read_text(encoding="utf-8").splitlines() if x]


def test_there_are_at_least_200_labelled_commands_with_valid_frames() -> None:
    rows = _rows("commands.jsonl")
    for row in rows:
        frames = frames_from_json(row["frames"])
        assert row["outcome"] in ("frames", "error", "clarify"), row
        assert bool(frames) == (row["outcome"] == "frames"), row
    assert len(rows) >= 200


def test_there_are_at_least_40_dialogues_with_valid_final_frames() -> None:
    rows = _rows("dialogues.jsonl")
    for row in rows:
        frames_from_json(row["frames"])
        assert row["kind"] in ("plan", "question", "ack", "cancelled", "cannot"), row
        assert row["turns"], row
    assert len(rows) >= 40


def test_command_ids_are_unique() -> None:
    ids = [row["id"] for row in _rows("commands.jsonl")]
    assert len(ids) == len(set(ids))


GPSR_FILES = ("gpsr_dev.jsonl", "gpsr_test.jsonl")
COMMAND_KEYS = {"id", "category", "text", "outcome", "frames"}


def test_each_gpsr_set_has_60_to_80_commands_in_the_commands_schema() -> None:
    for name in GPSR_FILES:
        rows = _rows(name)
        assert 60 <= len(rows) <= 80, name
        for row in rows:
            assert set(row) == COMMAND_KEYS, row
            assert row["outcome"] in ("frames", "error", "clarify"), row


def test_gpsr_labels_are_frames_that_frames_from_json_reads() -> None:
    for name in GPSR_FILES:
        for row in _rows(name):
            frames = frames_from_json(row["frames"])
            assert bool(frames) == (row["outcome"] == "frames"), row


def test_no_gpsr_command_is_in_both_the_dev_and_the_test_set() -> None:
    dev, test = ({str(r["text"]).lower() for r in _rows(name)} for name in GPSR_FILES)
    assert not dev & test


def test_gpsr_ids_are_unique_across_both_sets() -> None:
    ids = [row["id"] for name in GPSR_FILES for row in _rows(name)]
    assert len(ids) == len(set(ids))


def test_the_gpsr_files_are_what_the_seeded_generator_writes(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    spec = importlib.util.spec_from_file_location("gpsr_set", DATA.parent / "gpsr_set.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    monkeypatch.setitem(sys.modules, "gpsr_set", module)  # dataclasses look it up
    spec.loader.exec_module(module)
    assert module.main(["--out", str(tmp_path)]) == 0
    for name in GPSR_FILES:
        assert (tmp_path / name).read_text() == (DATA / name).read_text(), name


PUBLIC_KEYS = COMMAND_KEYS | {"source"}


def test_the_public_gpsr_set_has_60_to_100_commands_with_a_source_each() -> None:
    rows = _rows("gpsr_public.jsonl")
    assert 60 <= len(rows) <= 100
    for row in rows:
        assert set(row) == PUBLIC_KEYS, row
        assert str(row["source"]).strip(), row
        assert row["outcome"] in ("frames", "error", "clarify"), row


def test_public_gpsr_labels_are_frames_that_frames_from_json_reads() -> None:
    for row in _rows("gpsr_public.jsonl"):
        frames = frames_from_json(row["frames"])
        assert bool(frames) == (row["outcome"] == "frames"), row


def test_public_gpsr_ids_and_texts_are_unique_and_new() -> None:
    rows = _rows("gpsr_public.jsonl")
    texts = [str(r["text"]).lower() for r in rows]
    assert len({r["id"] for r in rows}) == len(rows)
    assert len(set(texts)) == len(texts)
    generated = {str(r["text"]).lower() for name in GPSR_FILES for r in _rows(name)}
    assert not set(texts) & generated
