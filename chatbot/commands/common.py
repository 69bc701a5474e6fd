"""What the JSON commands share: their error type and keeping stdout for JSON only."""

from __future__ import annotations

import os
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING, Any, TextIO

if TYPE_CHECKING:
    from kb.worldspec import WorldSpec
    from sim.script import Script


class CommandError(Exception):
    """Bad input to a command; the message is for a person, ``status`` for the JSON."""

    def __init__(self, message: str, status: str = "error", **extra: Any) -> None:
        super().__init__(message)
        self.status = status
        self.extra = extra


def json_stdout() -> TextIO:
    """Return a text stream on the real stdout, kept while fd 1 points at stderr."""
    sys.stdout.flush()
    return os.fdopen(os.dup(sys.stdout.fileno()), "w", encoding="utf-8", closefd=True)


@contextmanager
def c_stdout_to_stderr() -> Iterator[None]:
    """Send what C libraries (pybullet, rerun) print on fd 1 to stderr meanwhile."""
    sys.stdout.flush()
    saved = os.dup(1)
    try:
        os.dup2(2, 1)
        yield
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(saved)


def load_events_file(path: str | None, world: WorldSpec) -> Script | None:
    """Return the scripted events of a YAML file (None: no file), checked against the world.

    Keys are read as written, so an added object's ``on:`` is not YAML 1.1's true.
    """
    if path is None:
        return None
    from kb.safeload import compose_yaml, read_document
    from kb.worldspec import WorldError
    from kb.yamlnodes import plain_value
    from sim.script import ScriptError, load_script

    try:
        node = compose_yaml(read_document(path), path)
        items = None if node is None else plain_value(node, path)
    except WorldError as error:  # unreadable, invalid or unsafe YAML, with file:line
        raise CommandError(str(error)) from None
    if items is not None and not isinstance(items, list):
        raise CommandError(f"{path}: the events must be a YAML list")
    try:
        return load_script(items, world)
    except ScriptError as error:
        raise CommandError(f"{path}: {error}") from None
