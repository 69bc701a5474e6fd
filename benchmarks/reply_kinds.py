"""The kind of reply single turns get, on turns written the way people type (issue 11).

Each line of the set is ``{"turns": [...], "kind": K, "about": A}``: a fresh
conversation on the default house (no simulator); only the last turn's reply kind is
judged (the earlier turns set the scene: "bring me the remote" before "it's on the
sofa"). Prints JSON: right per kind of turn (statements, remarks, needs, questions,
commands), the confusions, and each miss with the robot's words.

    python benchmarks/reply_kinds.py [SET ...]

The default sets are the test's (tests/dialogue_acts/data/reply_kinds.jsonl), fitted
on, and a held-back half written with it (benchmarks/data/reply_kinds_heldback.jsonl),
scored only to see whether the fitted rules carry over.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter, defaultdict
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from benchmarks.plan_eval import semplan_jsonl  # noqa: E402

DEFAULT_SETS = (
    REPO / "tests" / "dialogue_acts" / "data" / "reply_kinds.jsonl",
    REPO / "benchmarks" / "data" / "reply_kinds_heldback.jsonl",
)


def score(path: Path) -> dict[str, Any]:
    """Return the right kinds, the confusions and the misses of one set."""
    items = [json.loads(line) for line in path.read_text().splitlines() if line.strip()]
    answers = semplan_jsonl(["dialogue", "--jsonl"], [json.dumps(i["turns"]) for i in items])
    by_about: dict[str, Counter[str]] = defaultdict(Counter)
    confusion: Counter[str] = Counter()
    misses = []
    for item, answer in zip(items, answers, strict=True):
        last = (answer.get("turns") or [{"kind": "error", "text": answer.get("error", "")}])[-1]
        right = last["kind"] == item["kind"]
        by_about[item["about"]]["right" if right else "wrong"] += 1
        if not right:
            confusion[f"{item['kind']} -> {last['kind']}"] += 1
            misses.append(f"{' / '.join(item['turns'])} => [{last['kind']}] {last['text']}")
    total = sum(c["right"] for c in by_about.values())
    return {
        "set": str(path.relative_to(REPO) if path.is_relative_to(REPO) else path),
        "right": f"{total}/{len(items)}",
        "by_about": {k: f"{v['right']}/{v['right'] + v['wrong']}" for k, v in by_about.items()},
        "confusions": dict(confusion.most_common()),
        "misses": misses,
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sets", nargs="*", type=Path, default=list(DEFAULT_SETS))
    args = parser.parse_args()
    print(json.dumps([score(path) for path in args.sets], indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
