"""The labelled dialogues, run on gold parses, end with the right frames (target 90%)."""

from __future__ import annotations

import json
from pathlib import Path

from asp.planner import Planner
from chatbot.dialogue import Dialogue
from chatbot.nlu.conllu import ParseTable
from kb.frames import Frame, frames_from_json
from kb.store import KnowledgeBase
from kb.world import load_world

ROOT = Path(__file__).resolve().parents[2]
GOLD = Path(__file__).resolve().parent / "data" / "dialogue_parses.conllu"


def _key(frames: tuple[Frame, ...]) -> list[tuple[object, ...]]:
    return [(f.action, f.object, f.source, f.goal, frozenset(f.modifiers)) for f in frames]


def test_nine_in_ten_labelled_dialogues_end_with_the_right_frames_on_gold_parses() -> None:
    table = ParseTable.from_conllu(GOLD.read_text(encoding="utf-8"))
    world = load_world(None)
    planner = Planner(time_limit_s=20)
    lines = (ROOT / "benchmarks" / "data" / "dialogues.jsonl").read_text().splitlines()
    rows = [json.loads(x) for x in lines if x]
    right = 0
    for row in rows:
        with KnowledgeBase.from_world(world) as kb:
            dialogue = Dialogue(kb, table, planner, confirm=bool(row.get("confirm")))
            replies = [dialogue.handle(turn) for turn in row["turns"]]
        last = replies[-1]
        frames_ok = row["kind"] not in ("plan", "question") or _key(last.frames) == _key(
            frames_from_json(row["frames"])
        )
        right += last.kind.value == row["kind"] and frames_ok
    assert right / len(rows) >= 0.9
