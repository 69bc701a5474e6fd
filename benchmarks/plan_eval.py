"""Text to plan on an evaluation set written without the rules (issue 12).

Each command of the set goes through `semplan plan --jsonl` (the path of
`semplan plan "<text>"`, models loaded once) on the default house, and is judged by
what a person sees: a solved plan whose goal is the expected one, a question, or a
refusal. Prints JSON: per expected outcome and per category, right / solved wrong /
question / refused / unsolvable / timeout, and the misses with what we did instead.

    python benchmarks/plan_eval.py [benchmarks/data/plan_eval_dev.jsonl] [--misses N]

The set's conditions are {"give": P, "thing": K, "n": N, "colour"...} | {"put": F,
...} | {"robot_at": R} | {"robot_near": P} | {"find": K, "in": R} | {"hold": K}; a
thing of a kind the set names by its category ("drink", "fruit") matches any kind of it.
Where the set says "ordered", the plan must meet its conditions in the set's order (the
step from which each holds to the end, `met_from_step`); else the verdict is out_of_order.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from collections import Counter, defaultdict
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from kb.types import TypeHierarchy  # noqa: E402
from kb.world import load_world  # noqa: E402

DEFAULT_SET = REPO / "benchmarks" / "data" / "plan_eval_dev.jsonl"
QUALITIES = ("colour", "size", "owner")


def semplan_jsonl(arguments: list[str], lines: list[str]) -> list[dict[str, Any]]:
    """Run `semplan ARGUMENTS` with one stdin line per item; return its JSON lines."""
    env = dict(os.environ, PYTHONPATH=str(REPO))
    env.setdefault("RERUN_ANALYTICS_DIR", tempfile.mkdtemp(prefix="semplan-eval-rerun-"))
    done = subprocess.run(
        [sys.executable, "-m", "chatbot", *arguments],
        input="".join(line + "\n" for line in lines),
        capture_output=True,
        text=True,
        env=env,
        check=False,
    )
    answers = [json.loads(line) for line in done.stdout.splitlines() if line.strip()]
    if len(answers) != len(lines):
        sys.exit(f"semplan {arguments[0]} gave {len(answers)} lines for {len(lines)}:\n"
                 f"{done.stderr}")
    return answers


def plan_all(texts: list[str], time_limit: float) -> list[dict[str, Any]]:
    return semplan_jsonl(
        ["plan", "--jsonl", "--time-limit", str(time_limit)],
        [text.replace("\n", " ") for text in texts],
    )


class Judge:
    """Turns our goal into the set's conditions and compares."""

    def __init__(self) -> None:
        world = load_world(None)
        self.types = TypeHierarchy()
        self.room_of = {f.id: f.room for f in world.furniture}
        self.rooms = {r.id for r in world.rooms}
        self.people = {p.id for p in world.truth.people} | {p.id for p in world.knowledge.people}
        self.person_room = {p.id: p.room for p in world.knowledge.people if p.room}
        # a thing the robot knows, picked by its id, has the qualities the house gives it
        self.known_qualities = {
            o.id: {q: getattr(o, q) for q in QUALITIES if getattr(o, q) is not None}
            for o in world.knowledge.objects
        }

    def outcome(self, answer: dict[str, Any]) -> str:
        status = answer["status"]
        message = answer.get("message") or answer.get("explanation") or ""
        if status == "solved":
            return "solved"
        if status == "clarify" or message.rstrip().endswith("?"):
            return "question"
        if status in ("unsolvable", "timeout"):
            return status
        return "refused"

    def verdict(self, expect: dict[str, Any], answer: dict[str, Any]) -> str:
        """Return right, or what we did instead: solved_wrong, question, refused, ..."""
        got = self.outcome(answer)
        wanted = expect["outcome"]
        if wanted != "solved":
            if got == wanted or (wanted == "refused" and got == "unsolvable"):
                return "right"
            return "solved_wrong" if got == "solved" else got
        if got != "solved":
            return got
        conditions = (answer.get("goal") or {}).get("conditions", [])
        ours = [{**self.condition(c), "_met": c.get("met_from_step")} for c in conditions]
        matched = self.same(expect["goal"], ours)
        if matched is None:
            return "solved_wrong"
        if expect.get("ordered") and not self.in_order(matched):
            return "out_of_order"
        return "right"

    @staticmethod
    def in_order(matched: list[dict[str, Any]]) -> bool:
        """Return True when the plan meets the conditions in the order the set lists
        them (the step from which each holds to the end rises)."""
        steps = [m["_met"] for m in matched]
        return None not in steps and all(a < b for a, b in zip(steps, steps[1:], strict=False))

    def condition(self, ours: dict[str, Any]) -> dict[str, Any]:
        """Our {pred, thing, target} in the set's words."""
        pred, thing, target = ours["pred"], ours["thing"], ours["target"]
        kind = thing["entity"] if thing["type"] == "robot" else thing["type"]
        qualities = {k: v for k, v in thing["qualities"].items() if k in QUALITIES}
        if thing["type"] == "robot":
            if pred == "inRoom" or target in self.room_of and pred == "isNear":
                return {"robot_at": target}
            return {"robot_near": target}
        human = thing["type"] in self.types and self.types.is_a(thing["type"], "human")
        if thing["entity"] in self.people or human:
            return {"robot_near": thing["entity"] or kind}  # finding a person: going to them
        base = {"thing": kind, "n": thing["count"], **qualities,
                "_known": self.known_qualities.get(thing["entity"] or "", {})}
        if pred == "isHeld":
            return {"hold": kind, **qualities} if target == "robot" else {"give": target, **base}
        if pred == "inRoom":
            return {"put": target, **base}
        if pred == "isPlaced":
            room = self.room_of.get(target or "") or ours.get("within")
            return {"put": target, **base, "_find_room": room}
        return {"_unknown": ours}

    def same(
        self, expected: list[dict[str, Any]], ours: list[dict[str, Any]]
    ) -> list[dict[str, Any]] | None:
        """Return our condition for each expected one, in the set's order, or None
        when they are not the same goal."""
        # Finding a person who is then given something is implied by the give.
        receivers = {o["give"] for o in ours if "give" in o}
        left = [o for o in ours if o.get("robot_near") not in receivers or "give" in o]
        matched = []
        for want in map(_set_words, expected):
            if self.implied_find(want, expected) or want.get("robot_near") in receivers:
                # coming to a person one hands a thing to is done by the handing over
                continue
            match = next((o for o in left if self.matches(want, o)), None)
            if match is None:
                return None
            left.remove(match)
            matched.append(match)
        return None if left else matched

    def implied_find(self, want: dict[str, Any], expected: list[dict[str, Any]]) -> bool:
        """Return True for a find the set lists beside what is then done with what is
        found ("find Alex, give him the remote": the give finds him; "find the remote,
        put it on the table": the put finds it), as our goals leave it implied."""
        if "find" not in want:
            return False
        found = want["find"]
        if "in" in want:
            # finding a person one then hands a thing to: where they were looked for
            # is no more than where to look first
            return any(other.get("give") == found for other in expected if other is not want)
        return any(
            other.get("give") == found
            or ("give" in other or "put" in other) and self.kind_ok(found, other.get("thing"))
            for other in expected
            if other is not want
        )

    def matches(self, want: dict[str, Any], ours: dict[str, Any]) -> bool:
        if "find" in want:
            found = want["find"]
            is_person = found in self.people or found not in self.types
            if is_person and ours.get("robot_near") == found:
                return True
            if "put" not in ours or not self.kind_ok(found, ours.get("thing")):
                return False
            room = want.get("in")
            return room is None or ours.get("_find_room") == room or ours["put"] == room
        if "robot_at" in ours and want.get("robot_near") in self.room_of:
            # the robot at a piece of furniture is the robot next to it, however written
            ours = {"robot_near": ours["robot_at"]}
        if "robot_near" in ours and "robot_at" in want and want["robot_at"] in self.rooms:
            # "come back here" is next to the speaker, in the room the speaker is in
            room = self.room_of.get(ours["robot_near"]) or self.person_room.get(ours["robot_near"])
            if room == want["robot_at"]:
                return True
        for key in ("give", "put", "robot_at", "robot_near", "hold"):
            if key in want:
                if key not in ours:
                    return False
                if key == "hold":
                    kind = self.kind_ok(want["hold"], ours["hold"])
                    return kind and self.qualities_ok(want, ours)
                if ours[key] != want[key]:
                    return False
                if key in ("give", "put"):
                    return (
                        self.kind_ok(want.get("thing"), ours.get("thing"))
                        and int(want.get("n", 1)) == int(ours.get("n", 1))
                        and self.qualities_ok(want, ours)
                    )
                return True
        return False

    def kind_ok(self, want: str | None, ours: str | None) -> bool:
        if want is None or ours is None:
            return want == ours
        return want == ours or (ours in self.types and want in self.types
                                and self.types.is_a(ours, want))

    @staticmethod
    def qualities_ok(want: dict[str, Any], ours: dict[str, Any]) -> bool:
        """Each quality the set names is ours, said or (for a known thing picked by its
        id, "the red one" of the books) the thing's own; none the set leaves out is said."""
        known = ours.get("_known") or {}
        return all(
            want[q] in (ours.get(q), known.get(q)) if q in want else ours.get(q) is None
            for q in QUALITIES
        )


def _set_words(want: dict[str, Any]) -> dict[str, Any]:
    """Return a condition of the set with its synonyms in the one spelling: a thing put
    in a room may be written {"put_in_room": R} as well as {"put": R}."""
    if "put_in_room" in want:
        want = {"put": want["put_in_room"], **{k: v for k, v in want.items() if k != "put_in_room"}}
    return want


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("set", nargs="?", type=Path, default=DEFAULT_SET)
    parser.add_argument("--misses", type=int, default=40, help="list up to N misses")
    parser.add_argument("--time-limit", type=float, default=10.0)
    args = parser.parse_args()
    items = [json.loads(line) for line in args.set.read_text().splitlines() if line.strip()]
    answers = plan_all([i["text"] for i in items], args.time_limit)
    judge = Judge()
    overall: Counter[str] = Counter()
    by_category: dict[str, Counter[str]] = defaultdict(Counter)
    by_outcome: dict[str, Counter[str]] = defaultdict(Counter)
    misses = []
    times = sorted(float((a.get("stats") or {}).get("time_s", 0.0)) for a in answers)
    for item, answer in zip(items, answers, strict=True):
        verdict = judge.verdict(item["expect"], answer)
        overall[verdict] += 1
        by_category[item["category"]][verdict] += 1
        by_outcome[item["expect"]["outcome"]][verdict] += 1
        if verdict != "right":
            got = answer.get("message") or [
                judge.condition(c) for c in (answer.get("goal") or {}).get("conditions", [])
            ]
            misses.append({"id": item["id"], "text": item["text"], "verdict": verdict,
                           "expected": item["expect"], "got": got})
    report = {
        "set": str(args.set.relative_to(REPO) if args.set.is_relative_to(REPO) else args.set),
        "commands": len(items),
        "right": overall["right"],
        "right_pct": round(100 * overall["right"] / max(len(items), 1), 1),
        "verdicts": dict(overall),
        "by_expected_outcome": {k: dict(v) for k, v in sorted(by_outcome.items())},
        "by_category": {
            k: f"{v['right']}/{sum(v.values())}" for k, v in sorted(by_category.items())
        },
        "plan_time_s": {
            "median": round(times[len(times) // 2], 3) if times else 0.0,
            "p95": round(times[int(len(times) * 0.95)], 3) if times else 0.0,
            "max": round(times[-1], 3) if times else 0.0,
        },
        "misses": misses[: args.misses],
    }
    print(json.dumps(report, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
