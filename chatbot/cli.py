"""The `semplan` command: one sub-command module per job under chatbot/commands/."""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from collections.abc import Sequence

# Each module defines register(subparsers) and sets a `run(args) -> int` default.
# They are imported lazily so that `semplan --help` stays fast and a missing heavy
# dependency of one command does not break the others.
COMMAND_MODULES = (
    "chatbot.commands.chat",
    "chatbot.commands.parse",
    "chatbot.commands.dialogue",
    "chatbot.commands.plan",
    "chatbot.commands.run",
    "chatbot.commands.replay",
    "chatbot.commands.kb",
    "chatbot.commands.export_pddl",
    "chatbot.commands.sim",
    "chatbot.commands.models",
)


EXIT_BROKEN_PIPE = 141
"""What a shell reports for a command killed by SIGPIPE (128 + 13)."""


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    """Return the parser of every sub-command, or of ``only`` (a command's name) alone.

    Some command modules import the dialogue and the planner: ``only`` spares a command
    the others' imports (0.4 s of `semplan chat`'s start, before its models can load).
    """
    parser = argparse.ArgumentParser(
        prog="semplan",
        description="Semantic task planning for a service robot in an open world.",
    )
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMAND_MODULES:
        if only is not None and _command_name(name) != only:
            continue
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as error:
            if error.name != name:
                raise
            continue  # not built yet
        module.register(subparsers)
    return parser


def _command_name(module: str) -> str:
    return module.rsplit(".", 1)[-1].replace("_", "-")


def main(argv: Sequence[str] | None = None) -> int:
    words = sys.argv[1:] if argv is None else list(argv)
    named = {_command_name(m) for m in COMMAND_MODULES}
    parser = build_parser(words[0] if words and words[0] in named else None)
    args = parser.parse_args(argv)
    if not getattr(args, "run", None):
        # `semplan` alone asked for nothing: the help, on stderr, and a usage error's code
        parser.print_help(sys.stderr)
        return 2
    try:
        status: int = args.run(args)
    except BrokenPipeError:
        # The reader went away (`semplan parse --jsonl | head`): nothing left to say.
        # Point stdout at /dev/null so Python's own flush at exit does not complain.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return EXIT_BROKEN_PIPE
    return status


if __name__ == "__main__":
    sys.exit(main())
