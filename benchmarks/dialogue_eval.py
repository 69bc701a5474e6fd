"""Multi-turn dialogues on an evaluation set written without the rules (issue 11).

Each dialogue goes through `semplan dialogue --jsonl` (a fresh conversation on the
default house, no simulator) and is judged by what the person sees: the task it ends
with (the goal of the last plan not cancelled, against ``final_task`` in the words of
benchmarks/plan_eval.py), the kind of each reply, and whether each pronoun's referent
is in the frames of its turn's reply. A pronoun answered by a reply without frames
(a fact taken with "OK") cannot be checked from outside and counts as missed.

    python benchmarks/dialogue_eval.py [benchmarks/data/dialogue_eval_dev.jsonl]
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

from benchmarks.plan_eval import Judge, semplan_jsonl  # noqa: E402
from kb.world import load_world  # noqa: E402

DEFAULT_SET = REPO / "benchmarks" / "data" / "dialogue_eval_dev.jsonl"


def converse_all(dialogues: list[list[str]]) -> list[dict[str, Any]]:
    return semplan_jsonl(["dialogue", "--jsonl"], [json.dumps(turns) for turns in dialogues])


class Referents:
    """Whether a reply's frames mention a person, a kind or a place."""

    def __init__(self) -> None:
        world = load_world(None)
        self.type_of = {o.id: o.type for o in (*world.truth.objects, *world.knowledge.objects)}

    def mentioned(self, referent: str | list[str], frames: list[dict[str, Any]]) -> bool:
        """A pronoun for several ("both of them": a list) is right when each is."""
        if isinstance(referent, list):
            return bool(referent) and all(self.mentioned(one, frames) for one in referent)
        for frame in frames:
            words = [frame.get(slot) for slot in ("object", "source", "goal", "actor")]
            if referent in words:
                return True
            thing = frame.get("object")
            if thing is not None and self.type_of.get(thing) == referent:
                return True
        return False


def _spread(seconds: list[float]) -> dict[str, float]:
    """Return the median and the 95th percentile of some turn times."""
    if not seconds:
        return {}
    ranked = sorted(seconds)
    return {
        "median": ranked[len(ranked) // 2],
        "p95": ranked[min(len(ranked) - 1, int(0.95 * len(ranked)))],
        "turns": len(ranked),
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("set", nargs="?", type=Path, default=DEFAULT_SET)
    parser.add_argument("--misses", type=int, default=40, help="list up to N wrong final tasks")
    args = parser.parse_args()
    items = [json.loads(line) for line in args.set.read_text().splitlines() if line.strip()]
    answers = converse_all([[t["user"] for t in item["turns"]] for item in items])
    judge, referents = Judge(), Referents()
    task_right = 0
    by_category: dict[str, Counter[str]] = defaultdict(Counter)
    kinds: Counter[str] = Counter()
    confusion: Counter[str] = Counter()
    pronouns = Counter[str]()
    misses = []
    for item, answer in zip(items, answers, strict=True):
        ours = _conditions(judge, answer.get("task"))
        right = (not item["final_task"] and not ours) or (
            bool(item["final_task"]) and judge.same(item["final_task"], ours) is not None
        )
        task_right += right
        by_category[item["category"]]["right" if right else "wrong"] += 1
        for turn, reply in zip(item["turns"], answer["turns"], strict=False):
            same_kind = reply["kind"] == turn["expect_reply"]
            kinds["right" if same_kind else "wrong"] += 1
            if not same_kind:
                confusion[f"{turn['expect_reply']} -> {reply['kind']}"] += 1
            for referent in (turn.get("pronouns") or {}).values():
                pronouns["tried"] += 1
                pronouns["right"] += referents.mentioned(referent, reply["frames"])
        if not right:
            misses.append({
                "id": item["id"],
                "turns": [f"{r['user']} => [{r['kind']}] {r['text']}" for r in answer["turns"]],
                "expected": item["final_task"],
                "got": ours,
            })
    report = {
        "set": str(args.set.relative_to(REPO) if args.set.is_relative_to(REPO) else args.set),
        "dialogues": len(items),
        "final_task_right": task_right,
        "final_task_pct": round(100 * task_right / max(len(items), 1), 1),
        "pronouns_right": f"{pronouns['right']}/{pronouns['tried']}",
        "reply_kinds_right": f"{kinds['right']}/{kinds['right'] + kinds['wrong']}",
        "reply_kind_confusions": dict(confusion.most_common()),
        # speed (issue 11): understanding a turn, and a turn that plans, after load
        "turn_s": _spread([r["seconds"] for a in answers for r in a["turns"]
                           if r["kind"] != "plan"]),
        "planning_turn_s": _spread([r["seconds"] for a in answers for r in a["turns"]
                                    if r["kind"] == "plan"]),
        "by_category": {
            k: f"{v['right']}/{v['right'] + v['wrong']}" for k, v in sorted(by_category.items())
        },
        "misses": misses[: args.misses],
    }
    print(json.dumps(report, indent=2))
    return 0


def _conditions(judge: Judge, task: dict[str, Any] | None) -> list[dict[str, Any]]:
    if not task or not task.get("goal"):
        return []
    return [judge.condition(c) for c in task["goal"]["conditions"]]


if __name__ == "__main__":
    sys.exit(main())
