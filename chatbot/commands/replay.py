"""`semplan replay FILE...`: run transcripts on the real stack, one line each.

Prints `PASS name (seconds)` or `FAIL name` with the reasons, then the closing line
`N passed, N failed`; the exit status is 0 only when none failed, 1 when one failed,
2 when a file could not be read as a transcript (it is said before anything runs).
"""

from __future__ import annotations

import argparse
import json
import sys
import traceback
from pathlib import Path

from chatbot.replay import ReplayResult, replay


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser(
        "replay",
        help="replay dialogue transcripts as tests (real parser, planner and simulator)",
        description="Replay transcripts (YAML) on the real stack: the shipped stanza models, "
        "the dialogue manager, clingo, the executive and the pybullet simulator, headless. "
        "Prints one line per transcript and closes with 'N passed, N failed'.",
    )
    parser.add_argument("files", nargs="+", metavar="FILE", type=Path, help="transcript files")
    parser.add_argument("--models", metavar="DIR", type=Path, help="stanza models folder")
    parser.add_argument(
        "--host",
        choices=("process", "thread"),
        default="process",
        help="where the physics runs (default: a child process)",
    )
    parser.add_argument(
        "--json", action="store_true", help="print one JSON object per transcript instead"
    )
    parser.add_argument(
        "-v", "--verbose", action="store_true", help="also print what the robot said"
    )
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from chatbot.nlu.pipeline import ModelsMissingError, load_parser
    from chatbot.transcript import TranscriptError, load_transcript
    from kb.world import WorldError

    # Read every file before the models load (seconds): a file that cannot be read
    # is said at once, and is bad input (exit 2), not a failed test.
    unreadable: dict[Path, str] = {}
    for path in args.files:
        try:
            load_transcript(path)
        except (TranscriptError, WorldError, OSError) as error:
            unreadable[path] = str(error)
    readable = [path for path in args.files if path not in unreadable]
    parser = None
    if readable:
        try:
            parser = load_parser(args.models)
        except ModelsMissingError as error:
            print(f"semplan replay: {error}", file=sys.stderr)
            return 2
    passed = failed = 0
    for path in args.files:
        if path in unreadable:
            _print_unreadable(path, unreadable[path], as_json=args.json)
            failed += 1
            continue
        assert parser is not None  # loaded since this file is readable
        try:
            result = replay(path, parser, host=args.host)
        except Exception as error:  # a bug the transcript found: it fails, the rest go on
            traceback.print_exc(file=sys.stderr)
            _print_crash(path, error, as_json=args.json)
            failed += 1
            continue
        _print(result, as_json=args.json, verbose=args.verbose)
        passed, failed = passed + result.passed, failed + (not result.passed)
    print(f"{passed} passed, {failed} failed")
    if unreadable:
        return 2
    return 0 if failed == 0 else 1


def _print_crash(path: Path, error: Exception, *, as_json: bool) -> None:
    reason = f"the replay stopped with an internal error: {type(error).__name__}: {error}"
    if as_json:
        print(json.dumps({"transcript": str(path), "name": path.stem, "passed": False,
                          "failures": [reason], "wall_s": 0.0, "said": []}))
        return
    print(f"FAIL {path.name}: {reason}")
    sys.stdout.flush()


def _print_unreadable(path: Path, reason: str, *, as_json: bool) -> None:
    if as_json:
        print(json.dumps({"transcript": str(path), "name": path.stem, "passed": False,
                          "failures": [reason], "wall_s": 0.0, "said": []}))
        return
    print(f"FAIL {path.name}: cannot be read")
    print(f"    - {reason}")


def _print(result: ReplayResult, *, as_json: bool, verbose: bool) -> None:
    if as_json:
        print(
            json.dumps(
                {
                    "transcript": str(result.path),
                    "name": result.name,
                    "passed": result.passed,
                    "failures": result.failures,
                    "wall_s": round(result.wall_s, 2),
                    "said": result.said,
                }
            )
        )
        return
    verdict = "PASS" if result.passed else "FAIL"
    print(f"{verdict} {result.path.name}: {result.name} ({result.wall_s:.1f} s)")
    for failure in result.failures:
        print(f"    - {failure}")
    if verbose:
        for line in result.said:
            print(f"    robot: {line}")
    sys.stdout.flush()
