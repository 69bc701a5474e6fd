"""README's table of commands and `semplan --help` name the same sub-commands."""

from __future__ import annotations

import argparse
import re
from pathlib import Path

from chatbot.cli import build_parser

README = Path(__file__).resolve().parents[1] / "README.md"


def test_readme_lists_exactly_the_sub_commands_semplan_has() -> None:
    parser = build_parser()
    actions = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    commands = set(actions[0].choices)
    table = re.findall(r"^\| `semplan ([a-z-]+)", README.read_text(), flags=re.MULTILINE)
    assert set(table) == commands
