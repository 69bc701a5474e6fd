"""Bad input, broken files, crashes and faults: each family of issue 16, tried for real.

Every module of benchmarks/robustness/ but ``common`` is a family (its ``trials``
makes its own inputs in a fresh folder and runs the real command on each). Prints one
JSON object: per family, tried / handled / crashed / hung / data lost / injected, the
worst time and memory, and the trials that were not handled. A script, not a test:
some families take minutes (the SIGKILL trials above all).

    python benchmarks/robustness_bench.py [--family NAME ...] [--verbose]
"""

from __future__ import annotations

import argparse
import importlib
import json
import pkgutil
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks import robustness  # noqa: E402
from benchmarks.robustness.common import Trial  # noqa: E402


def families() -> dict[str, Any]:
    found = {}
    for info in pkgutil.iter_modules(robustness.__path__):
        if info.name == "common":
            continue
        module = importlib.import_module(f"benchmarks.robustness.{info.name}")
        found[module.FAMILY] = module
    return found


def summary(trials: list[Trial], seconds: float, verbose: bool) -> dict[str, Any]:
    result: dict[str, Any] = {
        "tried": len(trials),
        "handled": sum(t.handled for t in trials),
        "crashed": sum(t.crashed for t in trials),
        "hung": sum(t.hung for t in trials),
        "data_lost": sum(t.data_lost for t in trials),
        "injected": sum(t.injected for t in trials),
        "worst_s": round(max((t.seconds for t in trials), default=0.0), 2),
        "worst_mb": round(max((t.peak_mb for t in trials), default=0.0), 1),
        "family_s": round(seconds, 1),
        "not_handled": [f"{t.name}: {t.note}" for t in trials if not t.handled],
    }
    if verbose:
        result["trials"] = [f"{t.name}: {t.note}" for t in trials]
    return result


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--family", action="append", help="only these families")
    parser.add_argument("--verbose", action="store_true", help="list every trial")
    args = parser.parse_args()
    chosen = families()
    if args.family:
        unknown = set(args.family) - set(chosen)
        if unknown:
            parser.error(f"no family {', '.join(sorted(unknown))}; there are {sorted(chosen)}")
        chosen = {name: chosen[name] for name in args.family}
    report: dict[str, Any] = {}
    for name, module in chosen.items():
        began = time.perf_counter()
        with tempfile.TemporaryDirectory(prefix=f"semplan-robust-{name}-") as folder:
            trials = list(module.trials(Path(folder)))
        report[name] = summary(trials, time.perf_counter() - began, args.verbose)
        print(f"{name}: {report[name]['handled']}/{report[name]['tried']}", file=sys.stderr)
    print(json.dumps(report, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
