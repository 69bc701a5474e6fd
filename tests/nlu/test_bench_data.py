"""The labelled benchmark data is well formed and big enough."""

from __future__ import annotations

import json
from pathlib import Path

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
