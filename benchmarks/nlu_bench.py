"""Benchmark the language understanding: exact frames, dialogues, parser, latency (JSON).

    python benchmarks/nlu_bench.py [--models DIR | --official] [--world FILE]
        [--commands FILE] [--dialogues FILE] [--gold FILE.conllu] [--failures]

Exact frames: the frames (action, actor, object, source, goal, modifiers as a set) must
equal the label, in order; a command labelled "error" or "clarify" must get an error or
a question. A dialogue succeeds when its last reply is of the labelled kind with the
labelled frames. Latency is measured after the parser is loaded, per utterance.
With --gold, UAS/LAS are computed on gold sentences whose words the parser reproduces.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from collections import defaultdict
from collections.abc import Sequence
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from asp.planner import Planner  # noqa: E402
from chatbot.dialogue import Dialogue  # noqa: E402
from chatbot.nlu.conllu import ParseTable, parse_from_conllu  # noqa: E402
from chatbot.nlu.coref import Discourse  # noqa: E402
from chatbot.nlu.parse import Parse  # noqa: E402
from chatbot.nlu.understand import Understander  # noqa: E402
from kb.frames import Frame, frames_from_json  # noqa: E402
from kb.lexicon import Lexicon  # noqa: E402
from kb.store import KnowledgeBase  # noqa: E402
from kb.world import load_world  # noqa: E402

DATA = Path(__file__).resolve().parent / "data"


class TimedParser:
    """Wraps a parser and records how long each parse took."""

    def __init__(self, parser: Any) -> None:
        self.parser = parser
        self.seconds: list[float] = []

    def parse(self, text: str) -> Parse:
        began = time.perf_counter()
        try:
            result: Parse = self.parser.parse(text)
            return result
        finally:
            self.seconds.append(time.perf_counter() - began)


def key(frames: Sequence[Frame]) -> list[tuple[Any, ...]]:
    """Return frames in a comparable form: modifiers as a set."""
    return [
        (f.action.value, f.actor, f.object, f.source, f.goal,
         frozenset((m.attr.value, m.of, m.value) for m in f.modifiers))
        for f in frames
    ]


def read_jsonl(path: Path) -> list[dict[str, Any]]:
    return [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines() if line]


def bench_commands(
    items: list[dict[str, Any]], parser: TimedParser, lexicon: Lexicon, failures: bool
) -> tuple[dict[str, Any], list[float], list[float]]:
    understander = Understander(parser, lexicon)
    by_category: dict[str, list[bool]] = defaultdict(list)
    totals: list[float] = []
    semantics: list[float] = []
    wrong = []
    for item in items:
        parsed_before = len(parser.seconds)
        began = time.perf_counter()
        result = understander.understand(item["text"], Discourse())
        total = time.perf_counter() - began
        parse_s = sum(parser.seconds[parsed_before:])
        totals.append(total)
        semantics.append(total - parse_s)
        outcome = item["outcome"]
        if outcome == "error":
            right = result.error is not None
        elif outcome == "clarify":
            right = result.clarify is not None
        else:
            right = result.ok and key(result.frames) == key(frames_from_json(item["frames"]))
        by_category[item["category"]].append(right)
        if not right:
            wrong.append({"id": item["id"], "text": item["text"], "got": result.to_json()})
    report = summary(by_category)
    if failures:
        report["failures"] = wrong
    return report, totals, semantics


def bench_dialogues(
    items: list[dict[str, Any]], parser: TimedParser, world: str | None, failures: bool
) -> dict[str, Any]:
    spec = load_world(world)
    planner = Planner(time_limit_s=10)
    by_category: dict[str, list[bool]] = defaultdict(list)
    kinds_right = 0
    wrong = []
    for item in items:
        with KnowledgeBase.from_world(spec) as kb:
            dialogue = Dialogue(kb, parser, planner, confirm=bool(item.get("confirm")))
            replies = [dialogue.handle(turn) for turn in item["turns"]]
        last = replies[-1]
        kind_right = last.kind.value == item["kind"]
        frames_right = key(last.frames) == key(frames_from_json(item["frames"]))
        if item["kind"] not in ("plan", "question"):
            frames_right = True  # a cancel, an ack or a refusal has no frames to check
        kinds_right += kind_right
        right = kind_right and frames_right
        by_category[item["category"]].append(right)
        if not right:
            wrong.append({
                "id": item["id"], "turns": item["turns"],
                "replies": [r.text for r in replies], "kind": last.kind.value,
                "frames": [f.to_json() for f in last.frames],
            })
    report = summary(by_category)
    report["last_reply_kind_right"] = round(kinds_right / max(len(items), 1), 4)
    if failures:
        report["failures"] = wrong
    return report


def bench_gold(parser: TimedParser, gold: Path, limit: int) -> dict[str, Any]:
    """Return UAS/LAS on gold sentences whose words the parser reproduced."""
    blocks = gold.read_text(encoding="utf-8").strip().split("\n\n")[:limit]
    heads = labels = words = same_words = whole = 0
    for block in blocks:
        expected = parse_from_conllu(block)
        if len(expected.sentences) != 1:
            continue
        got = parser.parse(expected.text)
        want = expected.sentences[0].words
        found = [w for s in got.sentences[:1] for w in s.words]
        if len(got.sentences) != 1 or [w.text for w in found] != [w.text for w in want]:
            continue
        same_words += 1
        right = [(g.head == w.head, g.head == w.head and g.deprel == w.deprel)
                 for g, w in zip(found, want, strict=True)]
        heads += sum(h for h, _ in right)
        labels += sum(lab for _, lab in right)
        words += len(right)
        whole += all(lab for _, lab in right)
    return {
        "file": str(gold), "sentences": len(blocks), "same_words": same_words,
        "uas": round(100 * heads / max(words, 1), 2), "las": round(100 * labels / max(words, 1), 2),
        "whole_trees": round(100 * whole / max(same_words, 1), 2),
    }


def summary(by_category: dict[str, list[bool]]) -> dict[str, Any]:
    total = sum(len(v) for v in by_category.values())
    right = sum(sum(v) for v in by_category.values())
    return {
        "total": total,
        "right": right,
        "accuracy": round(right / max(total, 1), 4),
        "by_category": {
            c: {"n": len(v), "right": sum(v), "accuracy": round(sum(v) / len(v), 4)}
            for c, v in sorted(by_category.items())
        },
    }


def percentiles(seconds: list[float]) -> dict[str, float]:
    if not seconds:
        return {"median_ms": 0.0, "p95_ms": 0.0}
    ordered = sorted(seconds)
    p95 = ordered[min(len(ordered) - 1, round(0.95 * (len(ordered) - 1)))]
    return {"median_ms": round(1000 * statistics.median(ordered), 2),
            "p95_ms": round(1000 * p95, 2)}


def main(argv: Sequence[str] | None = None) -> int:
    options = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    options.add_argument("--models", type=Path)
    options.add_argument("--official", action="store_true")
    options.add_argument("--world")
    options.add_argument("--commands", type=Path, default=DATA / "commands.jsonl")
    options.add_argument("--dialogues", type=Path, default=DATA / "dialogues.jsonl")
    options.add_argument("--gold", type=Path, help="gold CoNLL-U for UAS/LAS")
    options.add_argument("--gold-limit", type=int, default=500)
    options.add_argument("--failures", action="store_true", help="list what went wrong")
    options.add_argument(
        "--gold-parses", type=Path, nargs="+",
        help="use these gold CoNLL-U parses (keyed by '# text') instead of the parser",
    )
    args = options.parse_args(argv)

    from chatbot.nlu.pipeline import load_parser, stdout_to_stderr

    loaded: Any
    if args.gold_parses is not None:
        loaded = ParseTable.from_conllu(
            "\n\n".join(path.read_text(encoding="utf-8") for path in args.gold_parses)
        )
        source, load_s = "gold parses " + ", ".join(map(str, args.gold_parses)), 0.0
    else:
        try:
            loaded = load_parser(args.models, official=args.official)
        except FileNotFoundError as error:
            print(json.dumps({"error": str(error)}))
            return 2
        source, load_s = loaded.source, loaded.load_seconds
    parser = TimedParser(loaded)
    with KnowledgeBase.from_world(load_world(args.world)) as kb:
        lexicon = Lexicon.from_snapshot(kb.snapshot())
    with stdout_to_stderr():
        commands, totals, semantics = bench_commands(
            read_jsonl(args.commands), parser, lexicon, args.failures
        )
        parse_only = list(parser.seconds)
        dialogues = bench_dialogues(read_jsonl(args.dialogues), parser, args.world, args.failures)
        gold = bench_gold(parser, args.gold, args.gold_limit) if args.gold else None
    print(json.dumps({
        "parser": {"source": source, "load_s": round(load_s, 2),
                   "gold": gold},
        "commands": commands,
        "dialogues": dialogues,
        "latency": {"utterance": percentiles(totals), "parse": percentiles(parse_only),
                    "semantics": percentiles(semantics)},
    }, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
