"""Starting a child process from inside a TUI, and keeping its C-level prints off the
screen: shared by the simulator's and the language models' children (sim/process.py,
chatbot/nlu/pipeline.py).

It lives in kb, the package both sides may import, because it is about the process, not
about either side.
"""

from __future__ import annotations

import contextlib
import os
import sys
from collections.abc import Iterator
from pathlib import Path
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


def send_output_to(output: Path | None) -> None:
    """Point this process's C-level stdout and stderr at ``output`` (None: stderr).

    pybullet, torch and stanza print with C printf, past any Python redirect; in the chat
    the terminal belongs to Textual, so only replacing the descriptors keeps it clean.
    With no file both go to the parent's stderr, since the parent's stdout may be JSON;
    with one, both go to the end of that file.
    """
    if output is None:
        os.dup2(2, 1)
        return
    try:
        fd = os.open(output, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
    except OSError:
        fd = os.open(os.devnull, os.O_WRONLY)  # the log is lost, never the terminal's screen
    os.dup2(fd, 1)
    os.dup2(fd, 2)
    os.close(fd)
