"""Robustness family "partial": nothing of a command is silently dropped or misread.

Each input of benchmarks/data/partial_{dev,test}.jsonl goes through the chat's
Dialogue (a fresh conversation on the default house, the shipped parser loaded once)
and through the one-shot reading that `semplan plan` and `semplan run` use. It is
handled when what a person sees matches what was expected:

- ``plan``: the reply's frames are the expected ones (a question the house's
  knowledge raises about them, "Where can I find Mary?", "Which book?", counts too),
  and the words expected to be named back ("I didn't understand '...'") are named;
- ``question`` / ``refusal``: the reply is one, about the words expected in it.

A one-shot reading that returns frames for an input whose expected outcome is not a
plain plan is "silent" (`semplan plan` would have planned it without a word), and the
input is not handled.

    python benchmarks/robustness/partial.py [--split dev|test] [--failures]
"""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
import time
from collections import defaultdict
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[2]
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from asp.planner import Planner  # noqa: E402
from benchmarks.robustness.common import Trial, own_peak_mb  # noqa: E402
from chatbot.dialogue import Dialogue, Reply, ReplyKind  # noqa: E402
from chatbot.nlu.coref import Discourse  # noqa: E402
from chatbot.nlu.understand import Understander, Understanding  # noqa: E402
from chatbot.nlu.wording import ClarifyKind  # noqa: E402
from kb.frames import Attr, Frame  # noqa: E402
from kb.lexicon import Lexicon  # noqa: E402
from kb.store import KnowledgeBase  # noqa: E402
from kb.world import load_world  # noqa: E402

FAMILY = "partial"
DATA = REPO / "benchmarks" / "data"
NAMED_BACK = "didn't understand"


def read_items(split: str) -> list[dict[str, Any]]:
    path = DATA / f"partial_{split}.jsonl"
    return [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines() if line]


def frame_key(frame: Frame) -> tuple[Any, ...]:
    """Return what a person would check of a frame: action, slots, count and qualities."""
    mods = {m.attr: m.value for m in frame.modifiers}
    number = mods.get(Attr.NUMBER)
    return (
        frame.action.value, frame.object, frame.goal,
        None if number in (None, 1) else number, mods.get(Attr.COLOUR), mods.get(Attr.SIZE),
    )


def expected_key(spec: dict[str, Any]) -> tuple[Any, ...]:
    number = spec.get("number")
    return (
        spec["action"], spec.get("object"), spec.get("goal"),
        None if number in (None, 1) else number, spec.get("colour"), spec.get("size"),
    )


def _about_the_house(reply: Reply) -> bool:
    """Return True for a question the KB raises about right frames (where, which)."""
    question = reply.question
    if question is None:
        return False
    where = question.kind is ClarifyKind.WHERE and question.slot in ("source", "person")
    return where or question.kind is ClarifyKind.WHICH


def judge(item: dict[str, Any], reply: Reply) -> tuple[bool, str]:
    """Return (handled, why not) for one reply of the dialogue."""
    text = reply.text.lower()
    expect = item["expect"]
    wanted = set(expect) if isinstance(expect, list) else {expect}
    if "plan" in wanted:
        kind_ok = reply.kind is ReplyKind.PLAN or (
            reply.kind is ReplyKind.QUESTION and _about_the_house(reply)
        )
        if not kind_ok:
            return False, f"{reply.kind.value}: {reply.text}"
        got = sorted(map(repr, map(frame_key, reply.frames)))
        want = sorted(map(repr, map(expected_key, item["frames"])))
        if got != want:
            return False, f"frames {got} != {want}"
        named = item.get("named_back", [])
        if named and not (NAMED_BACK in text and all(w.lower() in text for w in named)):
            return False, f"not named back: {reply.text}"
        if not named and NAMED_BACK in text:
            return False, f"named back words that were understood: {reply.text}"
        return True, ""
    kinds = {"question": ReplyKind.QUESTION, "refusal": ReplyKind.CANNOT}
    if reply.kind not in {kinds[w] for w in wanted}:
        return False, f"{reply.kind.value}: {reply.text}"
    if reply.kind is ReplyKind.QUESTION and _about_the_house(reply):
        return False, f"asked about the house, not about what was said: {reply.text}"
    missing = [w for w in item.get("says", []) if w.lower() not in text]
    if missing:
        return False, f"does not say {missing}: {reply.text}"
    return True, ""


def one_shot_silent(item: dict[str, Any], understanding: Understanding) -> bool:
    """Return True when `semplan plan` would plan frames a person did not get."""
    from chatbot.nlu import one_shot_frames
    from kb.frames import FrameError

    try:
        frames = one_shot_frames(understanding)
    except FrameError:
        return False
    expect = item["expect"]
    if expect != "plan" or item.get("named_back"):
        return True
    done = [f for f in frames if not any(m.attr is Attr.NEGATION for m in f.modifiers)]
    got = sorted(map(repr, map(frame_key, done)))
    return got != sorted(map(repr, map(expected_key, item["frames"])))


def run_split(split: str, failures: bool = False) -> tuple[dict[str, Any], list[Trial]]:
    from chatbot.nlu.pipeline import load_parser

    spec = load_world(None)
    with KnowledgeBase.from_world(spec) as kb:
        lexicon = Lexicon.from_snapshot(kb.snapshot())
    with contextlib.redirect_stdout(sys.stderr):
        parser = load_parser()
    understander = Understander(parser, lexicon)
    planner = Planner(time_limit_s=10)
    by_kind: dict[str, list[bool]] = defaultdict(list)
    trials: list[Trial] = []
    wrong: list[dict[str, Any]] = []
    silent = 0
    for item in read_items(split):
        began = time.perf_counter()
        crashed, why = False, ""
        try:
            with KnowledgeBase.from_world(spec) as kb:
                reply = Dialogue(kb, parser, planner).handle(item["text"])
            handled, why = judge(item, reply)
            quiet = one_shot_silent(item, understander.understand(item["text"], Discourse()))
            if quiet:
                handled, why = False, why or "semplan plan would plan it without a word"
        except Exception as error:  # a crash is a verdict, not the end of the bench
            crashed, handled, quiet, why = True, False, False, f"{type(error).__name__}: {error}"
        silent += quiet
        by_kind[item["kind"]].append(handled)
        trials.append(Trial(
            f"{split}:{item['id']}", handled, crashed=crashed,
            seconds=time.perf_counter() - began, peak_mb=own_peak_mb(), note=why,
        ))
        if not handled or quiet:
            wrong.append(
                {"id": item["id"], "text": item["text"], "why": why, "one_shot_silent": quiet}
            )
    report: dict[str, Any] = {
        "split": split,
        "tried": len(trials),
        "handled": sum(t.handled for t in trials),
        "crashed": sum(t.crashed for t in trials),
        "one_shot_silent": silent,
        "by_kind": {k: f"{sum(v)}/{len(v)}" for k, v in sorted(by_kind.items())},
        "worst_s": round(max((t.seconds for t in trials), default=0.0), 3),
        "peak_mb": round(own_peak_mb(), 1),
    }
    if failures:
        report["failures"] = wrong
    return report, trials


def trials(workdir: Path) -> Iterator[Trial]:
    """Yield the verdicts on the held-out test inputs (the dev set is for fixing)."""
    del workdir  # everything runs in-process on an in-memory KB
    yield from run_split("test")[1]


def main(argv: Sequence[str] | None = None) -> int:
    options = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    options.add_argument("--split", choices=("dev", "test"), default="dev")
    options.add_argument("--failures", action="store_true", help="list what was not handled")
    args = options.parse_args(argv)
    report, _ = run_split(args.split, args.failures)
    print(json.dumps(report, indent=2, ensure_ascii=False))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
