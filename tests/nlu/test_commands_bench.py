"""The labelled commands, read from gold parses, give the labelled frames (target 95%)."""

from __future__ import annotations

import json
from pathlib import Path

from chatbot.nlu.conllu import ParseTable
from chatbot.nlu.coref import Discourse
from chatbot.nlu.understand import Understander
from kb.frames import Frame, frames_from_json
from kb.lexicon import Lexicon
from kb.store import KnowledgeBase
from kb.world import load_world

DATA = Path(__file__).resolve().parents[2] / "benchmarks" / "data"


def _key(frames: tuple[Frame, ...]) -> list[tuple[object, ...]]:
    return [(f.action, f.object, f.source, f.goal, frozenset(f.modifiers)) for f in frames]


def test_ninety_five_in_a_hundred_labelled_commands_get_their_frames_on_gold_parses() -> None:
    table = ParseTable.from_conllu((DATA / "commands_gold.conllu").read_text(encoding="utf-8"))
    with KnowledgeBase.from_world(load_world(None)) as kb:
        understander = Understander(table, Lexicon.from_snapshot(kb.snapshot()))
    rows = [json.loads(x) for x in (DATA / "commands.jsonl").read_text().splitlines() if x]
    right = 0
    for row in rows:
        result = understander.understand(row["text"], Discourse())
        if row["outcome"] == "error":
            right += result.error is not None
        elif row["outcome"] == "clarify":
            right += result.clarify is not None
        else:
            right += result.ok and _key(result.frames) == _key(frames_from_json(row["frames"]))
    assert right / len(rows) >= 0.95


def test_every_labelled_command_has_a_gold_parse() -> None:
    table = ParseTable.from_conllu((DATA / "commands_gold.conllu").read_text(encoding="utf-8"))
    rows = [json.loads(x) for x in (DATA / "commands.jsonl").read_text().splitlines() if x]
    assert {r["text"] for r in rows} <= set(table.parses)
