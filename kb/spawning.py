"""Starting a child process from inside a TUI: one guard shared by the simulator's and the
language models' children (sim/process.py, chatbot/nlu/pipeline.py).

It lives in kb, the package both sides may import, because it is about the process, not
about either side.
"""

from __future__ import annotations

import contextlib
import sys
from collections.abc import Iterator
from typing import Any


@contextlib.contextmanager
def real_stdio() -> Iterator[None]:
    """Give multiprocessing the process's real stdout and stderr while it spawns.

    Textual replaces sys.stderr with an object whose fileno() is no real descriptor;
    multiprocessing's resource tracker passes that number on to the child and the spawn
    fails with "bad value(s) in fds_to_keep".
    """
    saved = sys.stdout, sys.stderr
    for name in ("stdout", "stderr"):
        stream, real = getattr(sys, name), getattr(sys, f"__{name}__")
        if not _has_fd(stream) and real is not None:
            setattr(sys, name, real)
    try:
        yield
    finally:
        sys.stdout, sys.stderr = saved


def _has_fd(stream: Any) -> bool:
    try:
        return int(stream.fileno()) >= 0
    except (AttributeError, OSError, ValueError):
        return False
