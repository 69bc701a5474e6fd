"""Parser benchmark: load time, latency per utterance, scores; one JSON object out.

    python benchmarks/parser_bench.py [--limit N] [--ewt] [--models-dir DIR]

Latency is measured on the command dev set, one ``Parser.parse`` call per utterance
(the way the chat uses it); scores are UPOS / UAS / LAS on the command dev set, and on
EWT dev too with --ewt (slower).  Everything the libraries print goes to stderr.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

from chatbot.nlu.pipeline import MODELS_DIR, load_parser, stdout_to_stderr
from chatbot.nlu.training import driver, evaluate, treebank
from chatbot.nlu.training.conllu import read_conllu


def percentile(values: list[float], share: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(share * (len(ordered) - 1)))]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--limit", type=int, default=300, help="utterances to time")
    parser.add_argument("--ewt", action="store_true", help="score EWT dev as well")
    parser.add_argument("--models-dir", type=Path, default=MODELS_DIR)
    args = parser.parse_args(argv)

    with tempfile.TemporaryDirectory() as tmp:
        dev_path = treebank.write_splits(Path(tmp))["dev"]
        commands = read_conllu(dev_path)[: args.limit]
        started = time.perf_counter()
        parser_ = load_parser(args.models_dir)
        load_s = time.perf_counter() - started
        latencies = []
        with stdout_to_stderr():
            parser_.parse("warm up")
            for sentence in commands:
                t0 = time.perf_counter()
                parser_.parse(sentence.text)
                latencies.append(time.perf_counter() - t0)
        dev_sets = {"commands-dev": dev_path}
        if args.ewt:
            dev_sets["ewt-dev"] = driver.ewt_dir() / "en_ewt-ud-dev.conllu"
        scores = evaluate.evaluate(args.models_dir, dev_sets)
    sizes = {p.name: p.stat().st_size for p in sorted(args.models_dir.glob("*.pt"))}
    print(json.dumps({
        "load_s": round(load_s, 3),
        "latency_ms": {"median": round(1000 * statistics.median(latencies), 1),
                       "p95": round(1000 * percentile(latencies, 0.95), 1),
                       "utterances": len(latencies)},
        "scores": [s.as_dict() for s in scores],
        "model_bytes": sizes,
        "model_total_mb": round(sum(sizes.values()) / 1e6, 2),
    }, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
