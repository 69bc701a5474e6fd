"""`semplan parse`: what a command means, as JSON (frames, a question, or an error).

With TEXT, one JSON object. Without it, one utterance a line is read from stdin and,
with --jsonl, exactly one JSON line is printed per input line, errors included, so a
bad line never stops a batch (without --jsonl a JSON list of the same objects).
Only JSON goes to stdout; whatever the models print goes to stderr.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from chatbot.nlu import LexiconError, lexicon_for_world
from chatbot.nlu.coref import Discourse
from chatbot.nlu.understand import Parser, Understander
from kb.lexicon import Lexicon

EXIT_OK, EXIT_NOT_UNDERSTOOD, EXIT_BAD_INPUT = 0, 1, 2

ParserLoader = Callable[[argparse.Namespace], Parser]


class ParseCommandError(Exception):
    """The command cannot run (no models, a bad world file); the message is for a person."""


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    parser = subparsers.add_parser(
        "parse",
        help="print the action frames of a command as JSON",
        description="Print what a command means as JSON: frames, a clarifying question "
        "or an error. Without TEXT, reads one utterance a line from stdin.",
    )
    parser.add_argument("text", nargs="?", help="the command (default: read lines from stdin)")
    parser.add_argument(
        "--jsonl", action="store_true", help="print one JSON line per input line"
    )
    add_reading_arguments(parser)
    parser.add_argument(
        "--context",
        action="store_true",
        help="read stdin lines as one conversation (pronouns refer to earlier lines)",
    )
    parser.set_defaults(run=run)


def add_reading_arguments(parser: argparse.ArgumentParser) -> None:
    """Add --world, --models and --official: the house whose words are read, and the
    models that read them (shared by every command that parses text itself)."""
    parser.add_argument("--world", metavar="FILE", help="world file (default: the default house)")
    parser.add_argument("--models", metavar="DIR", help="stanza models folder (default: shipped)")
    parser.add_argument(
        "--official", action="store_true", help="use stanza's official English models"
    )


def run(args: argparse.Namespace, load: ParserLoader | None = None) -> int:
    try:
        lexicon = load_lexicon(args.world)
        parser = (load or load_stanza)(args)
    except ParseCommandError as error:
        _print_failure(args, str(error))
        return EXIT_BAD_INPUT
    understander = Understander(_Quiet(parser), lexicon)
    if args.text is not None:
        result = understand_line(understander, args.text, Discourse())
        print(json.dumps(result, indent=None if args.jsonl else 2))
        return EXIT_NOT_UNDERSTOOD if result["error"] else EXIT_OK
    discourse = Discourse()
    results: list[dict[str, Any]] = []
    for line in _stdin_lines():
        context = discourse if args.context else Discourse()
        result = understand_line(understander, line, context)
        if args.jsonl:
            print(json.dumps(result), flush=True)
        else:
            results.append(result)
    if not args.jsonl:
        print(json.dumps(results, indent=2))
    return EXIT_OK


def _print_failure(args: argparse.Namespace, message: str) -> None:
    """Print the error for TEXT, or for each stdin line (one line out per line in)."""
    if args.text is not None:
        print(json.dumps({"text": args.text, "frames": [], "clarify": None, "error": message}))
        return
    results: list[dict[str, Any]] = [
        {"text": line, "frames": [], "clarify": None, "error": message} for line in _stdin_lines()
    ]
    if args.jsonl:
        for result in results:
            print(json.dumps(result))
    else:
        print(json.dumps(results, indent=2))


def understand_line(understander: Understander, line: str, discourse: Discourse) -> dict[str, Any]:
    """Return the JSON of one utterance; a failure of ours becomes its error, not a crash."""
    try:
        return understander.understand(line, discourse).to_json()
    except Exception as error:  # one bad line must never stop a batch
        return {"text": line, "frames": [], "clarify": None, "error": f"internal error: {error}"}


def load_lexicon(world: str | None) -> Lexicon:
    """Return the lexicon of what the robot knows at the start of ``world``."""
    try:
        return lexicon_for_world(world)
    except LexiconError as error:
        raise ParseCommandError(str(error)) from None


def load_stanza(args: argparse.Namespace) -> Parser:
    """Return the stanza parser (shipped models unless --models or --official)."""
    try:
        from chatbot.nlu import pipeline
    except ImportError as error:
        raise ParseCommandError(f"the English parser is not available: {error}") from None
    try:
        models = Path(args.models) if args.models else None
        return pipeline.load_parser(models, official=args.official)
    except FileNotFoundError as error:
        raise ParseCommandError(str(error)) from None
    except Exception as error:  # stanza raises many kinds; the user needs the message
        raise ParseCommandError(f"could not load the parser: {error}") from None


class _Quiet:
    """A parser whose prints (Python or C level) go to stderr, keeping stdout JSON only."""

    def __init__(self, parser: Parser) -> None:
        self.parser = parser

    def parse(self, text: str) -> Any:
        with _stdout_to_stderr():
            return self.parser.parse(text)


@contextlib.contextmanager
def _stdout_to_stderr() -> Iterator[None]:
    with contextlib.redirect_stdout(sys.stderr):
        yield


def _stdin_lines() -> Iterator[str]:
    """Yield stdin lines decoded leniently (bad UTF-8 becomes U+FFFD, not an exception)."""
    for raw in sys.stdin.buffer:
        yield raw.decode("utf-8", errors="replace").rstrip("\r\n")
