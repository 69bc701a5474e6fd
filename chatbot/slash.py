"""What a typed line means in the chat: a command for the robot, a /command, or a reply.

No Textual here, so every rule about user input is unit-testable: control characters
go, a huge paste is cut with a note, an empty line gets a gentle reply, and an unknown
/command gets a suggestion. The app only routes the result.
"""

from __future__ import annotations

import difflib
import re
import unicodedata
from dataclasses import dataclass
from enum import StrEnum

MAX_INPUT_CHARS = 500
"""Longer lines are cut: no spoken command is that long, and the parser's cost grows."""

# Cc: controls (escape sequences, NUL, bells); Cf: invisible format characters such as
# bidi overrides, which could make a line read differently from what the robot gets;
# Cs: lone surrogates, which cannot be encoded.
_DROPPED_CATEGORIES = frozenset({"Cc", "Cf", "Cs"})
# Terminal escape sequences in a paste (colours, titles) go whole, not just their ESC.
_ESCAPE_SEQUENCE = re.compile(r"\x1b(\[[0-?]*[ -/]*[@-~]|\][^\x07\x1b]*(\x07|\x1b\\)?|[@-Z\\-_])")


class Command(StrEnum):
    """A session command typed as /name."""

    HELP = "help"
    """List the commands and keys."""
    STOP = "stop"
    """Stop the current task."""
    WHY = "why"
    """Ask the robot what it is doing and why."""
    KB = "kb"
    """Show what the robot believes and assumes."""
    SAVE = "save"
    """Save the session as a transcript: /save FILE."""
    RESET = "reset"
    """Forget the session and start again in the same world."""
    WORLD = "world"
    """Start again in another world file: /world FILE."""
    FIND = "find"
    """Scroll the conversation to the newest line with these words: /find WORDS."""
    QUIT = "quit"
    """Stop the robot and leave."""


@dataclass(frozen=True)
class CommandSpec:
    usage: str
    summary: str
    takes_file: bool = False
    """It needs an argument after it (a file, or the words of /find)."""
    needs: str = "a file"
    """What the argument is, for the reply when it is missing."""


COMMANDS: dict[Command, CommandSpec] = {
    Command.HELP: CommandSpec("/help", "list the commands and keys"),
    Command.STOP: CommandSpec("/stop", "stop the current task"),
    Command.WHY: CommandSpec("/why", "ask the robot what it is doing and why"),
    Command.KB: CommandSpec("/kb", "show what the robot believes and what it assumes"),
    Command.SAVE: CommandSpec("/save FILE", "save this session as a replayable transcript", True),
    Command.RESET: CommandSpec("/reset", "forget this session and start again"),
    Command.WORLD: CommandSpec("/world FILE", "start again in another world file", True),
    Command.FIND: CommandSpec(
        "/find WORDS", "scroll the conversation back to WORDS", True, "the words to find"
    ),
    Command.QUIT: CommandSpec("/quit", "stop the robot and leave"),
}


@dataclass(frozen=True)
class Utterance:
    """A line for the robot (a command or an answer), cleaned; ``note`` says what changed."""

    text: str
    note: str | None = None

    def __post_init__(self) -> None:
        if not self.text.strip():
            raise ValueError("an utterance needs words")


@dataclass(frozen=True)
class SlashCommand:
    """A session command and its argument (the FILE of /save and /world)."""

    command: Command
    argument: str | None = None

    def __post_init__(self) -> None:
        if COMMANDS[self.command].takes_file != (self.argument is not None):
            raise ValueError(f"{COMMANDS[self.command].usage} got argument {self.argument!r}")


@dataclass(frozen=True)
class Rejected:
    """A line that goes nowhere, and what to tell the person."""

    reply: str


ChatInput = Utterance | SlashCommand | Rejected

EMPTY_REPLY = 'Tell me what to do, for example "bring me a coke", or type /help.'


def clean_text(raw: str) -> str:
    """Return ``raw`` without control or invisible characters, whitespace runs as one space."""
    kept = (
        " " if char.isspace() else char
        for char in _ESCAPE_SEQUENCE.sub("", raw)
        if char.isspace() or unicodedata.category(char) not in _DROPPED_CATEGORIES
    )
    return " ".join("".join(kept).split())


def read_line(raw: str, limit: int = MAX_INPUT_CHARS) -> ChatInput:
    """Return what a typed line means; an empty or blank line is Rejected with a hint."""
    text = clean_text(raw)
    if not text:
        return Rejected(EMPTY_REPLY)
    if text.startswith("/"):
        if len(text) > limit:
            return Rejected(f"That command is over {limit} characters long; nothing was done.")
        return _read_command(text)
    if len(text) <= limit:
        return Utterance(text)
    cut = text[:limit].rstrip()
    return Utterance(cut, f"That was long: I kept the first {limit} characters.")


def _read_command(text: str) -> SlashCommand | Rejected:
    name, _, rest = text[1:].partition(" ")
    name = name.lower()
    argument = _unquote(rest.strip())
    try:
        command = Command(name)
    except ValueError:
        return Rejected(_unknown_command_reply(name))
    spec = COMMANDS[command]
    if spec.takes_file and not argument:
        return Rejected(f"/{command} needs {spec.needs}: {spec.usage}")
    if not spec.takes_file and argument:
        return Rejected(f"/{command} takes nothing after it: type just {spec.usage}")
    return SlashCommand(command, argument or None)


def _unquote(text: str) -> str:
    if len(text) >= 2 and text[0] == text[-1] and text[0] in "'\"":
        return text[1:-1].strip()
    return text


def _unknown_command_reply(name: str) -> str:
    if not name:
        return "A command goes right after the slash, like /help."
    shown = name if len(name) <= 20 else name[:20] + "..."
    close = difflib.get_close_matches(name, [c.value for c in Command], n=1, cutoff=0.6)
    hint = f"Did you mean /{close[0]}? " if close else ""
    return f"I don't know /{shown}. {hint}Type /help for the commands."


def resolve_answer(text: str, choices: tuple[str, ...]) -> str:
    """Return the choice a number picks ("2" -> choices[1]); any other text unchanged."""
    if text.isdecimal() and 1 <= int(text) <= len(choices):
        return choices[int(text) - 1]
    return text


def help_lines(keys: tuple[tuple[str, str], ...]) -> tuple[str, ...]:
    """Return the help text: the /commands, then the ``(key, what it does)`` pairs."""
    width = max(len(spec.usage) for spec in COMMANDS.values())
    lines = ["Type a command for the robot, or answer its question. Session commands:"]
    lines += [f"  {spec.usage:<{width}}  {spec.summary}" for spec in COMMANDS.values()]
    if keys:
        lines.append("Keys:")
        key_width = max(len(key) for key, _ in keys)
        lines += [f"  {key:<{key_width}}  {what}" for key, what in keys]
    lines.append("When the robot offers choices, type the number or click one.")
    return tuple(lines)
