"""A reader that goes away early (`semplan ... | head`) ends the command quietly."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def test_a_closed_pipe_ends_the_command_without_a_traceback(tmp_path: Path) -> None:
    env = dict(os.environ, PYTHONPATH=str(REPO), RERUN_ANALYTICS_DIR=str(tmp_path))
    child = subprocess.Popen(
        [sys.executable, "-m", "chatbot", "dialogue", "--jsonl"],
        stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env,
    )
    assert child.stdin is not None and child.stdout is not None and child.stderr is not None
    # 57 KB in fits the pipe; the 300 KB of answers do not, so the child writes into
    # the closed pipe (more in than that and both sides would wait on full pipes)
    child.stdin.write(b"not a conversation\n" * 3000)
    child.stdin.close()
    assert child.stdout.readline().startswith(b'{"error"')
    child.stdout.close()
    stderr = child.stderr.read().decode()
    assert child.wait(timeout=120) == 141
    assert "Traceback" not in stderr
