"""What the JSON commands share: their error type and keeping stdout for JSON only."""

from __future__ import annotations

import os
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any, TextIO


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
