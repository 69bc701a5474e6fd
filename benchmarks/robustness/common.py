"""What every robustness family shares: a trial's verdict and a measured semplan run."""

from __future__ import annotations

import hashlib
import json
import os
import resource
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
SEMPLAN = [sys.executable, "-m", "chatbot"]

HANG_S = 60.0
"""A run still going after this long counts as hung (the planner's limit is 10 s)."""


@dataclass(frozen=True)
class Trial:
    """One bad input or fault and what came of it."""

    name: str
    handled: bool
    """A clear answer: a message or a refusal, the right exit code, nothing lost."""
    crashed: bool = False
    """A traceback, a signal or 'internal error'."""
    hung: bool = False
    data_lost: bool = False
    """A file the person had was changed, or a KB left unusable."""
    injected: bool = False
    """User text reached clingo as program text or became an entity id unchecked."""
    seconds: float = 0.0
    peak_mb: float = 0.0
    note: str = ""


@dataclass(frozen=True)
class Run:
    rc: int
    stdout: str
    stderr: str
    seconds: float
    peak_mb: float
    timed_out: bool = False
    env: dict[str, str] = field(default_factory=dict)

    @property
    def crashed(self) -> bool:
        """A Python traceback, a signal (the wrapper exits 128+N for signal N, as a
        shell does), or the CLI's own 'internal error'; a run cut off at the timeout
        is hung, not crashed."""
        if self.timed_out:
            return False
        return (
            "Traceback (most recent call last)" in self.stderr
            or self.rc > 128
            or "internal error" in self.stdout + self.stderr
        )


def semplan_env(workdir: Path) -> dict[str, str]:
    """An environment whose KB, state and rerun config live under ``workdir``."""
    env = dict(os.environ)
    env.update(
        SEMPLAN_KB=str(workdir / "default-kb.sqlite"),
        XDG_DATA_HOME=str(workdir / "data"),
        XDG_STATE_HOME=str(workdir / "state"),
        RERUN_ANALYTICS_DIR=str(workdir / "rerun"),
        PYTHONPATH=str(REPO),
    )
    return env


def run_semplan(
    args: list[str], workdir: Path, stdin: str | None = None, timeout: float = HANG_S
) -> Run:
    """Run ``semplan ARGS`` in a child, with its wall time and peak memory (RSS, MB)."""
    env = semplan_env(workdir)
    began = time.perf_counter()
    # Each run is its own child: ru_maxrss of RUSAGE_CHILDREN is the largest child so
    # far, so the peak is read from a wrapper that reports only its own child.
    wrapper = [
        sys.executable,
        "-c",
        "import resource,subprocess,sys;"
        "r=subprocess.run(sys.argv[1:]).returncode;"
        "sys.stderr.write('\\n@@peak_kb=%d\\n'%resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss);"
        "sys.exit(r if r>=0 else 128-r)",
        *SEMPLAN,
        *args,
    ]
    try:
        done = subprocess.run(
            wrapper,
            input=stdin,
            capture_output=True,
            text=True,
            timeout=timeout,
            env=env,
            cwd=workdir,
        )
    except subprocess.TimeoutExpired as expired:
        return Run(
            rc=-9,
            stdout=_text(expired.stdout),
            stderr=_text(expired.stderr),
            seconds=time.perf_counter() - began,
            peak_mb=0.0,
            timed_out=True,
        )
    stderr, peak_kb = _split_peak(done.stderr)
    return Run(
        rc=done.returncode,
        stdout=done.stdout,
        stderr=stderr,
        seconds=time.perf_counter() - began,
        peak_mb=peak_kb / 1024,
    )


def frames_json(action: str, thing: str | None, goal: str, count: int = 1) -> str:
    """The frames of one command, for `--frames` (no parser to load for each trial)."""
    modifiers: list[dict[str, object]] = []
    if thing is not None:
        modifiers.append({"attr": "determiner", "of": thing, "value": "indefinite"})
    if count > 1:
        modifiers.append({"attr": "number", "of": thing, "value": count})
    frame = {"action": action, "actor": "robot", "object": thing, "goal": goal}
    return json.dumps([{**frame, "source": None, "modifiers": modifiers}])


def file_digest(path: Path) -> str:
    """The SHA-256 of a file's bytes (to show a file was left as it was)."""
    return hashlib.sha256(path.read_bytes()).hexdigest()


def own_peak_mb() -> float:
    """This process's peak RSS in MB (for families that call the library directly)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def _split_peak(stderr: str) -> tuple[str, int]:
    marker = "\n@@peak_kb="
    head, _, tail = stderr.rpartition(marker)
    if not _:
        return stderr, 0
    return head, int(tail.strip() or 0)


def _text(value: bytes | str | None) -> str:
    if value is None:
        return ""
    return value if isinstance(value, str) else value.decode(errors="replace")
