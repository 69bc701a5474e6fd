"""The chat's own process stays light at start: the models load in a child process (it
never imports torch or stanza) and rerun opens only after the first answer; a line
typed before the backend started is answered once it is ready; models that cannot load
are said from that child's error."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
import threading
from pathlib import Path

CHAT = textwrap.dedent(
    """
    import json, sys, threading
    from pathlib import Path
    from chatbot.backend import GREETING, SimBackend
    from chatbot.session import RerunMode, RerunTarget, RobotSaid

    home = Path(sys.argv[1])
    seen = {}
    done = threading.Event()

    def heavy():
        return sorted(m for m in ("torch", "stanza", "rerun", "pybullet") if m in sys.modules)

    def emit(event):
        if not isinstance(event, RobotSaid):
            return
        if event.text.endswith(GREETING):
            seen["ready"] = heavy()
        elif event.text.startswith("Recording to"):
            seen["recording"] = heavy()
            done.set()
        elif "ready" in seen:
            seen.setdefault("answer", heavy())

    backend = SimBackend(world_path=None, kb_path=home / "kb.sqlite",
                         rerun=RerunTarget(RerunMode.SAVE, home / "chat.rrd"),
                         sim_output=home / "children.log")
    backend.submit("go to the kitchen")  # typed before the screen was even up
    backend.start(emit)
    done.wait(240)
    backend.shutdown(30)
    print(json.dumps(seen))
    """
)


def test_torch_never_loads_in_the_chat_and_rerun_only_after_the_first_answer(
    tmp_path: Path,
) -> None:
    env_home = {"XDG_DATA_HOME": str(tmp_path), "XDG_CONFIG_HOME": str(tmp_path)}
    done = subprocess.run(
        [sys.executable, "-c", CHAT, str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=300,
        env={**os.environ, **env_home},
    )
    assert done.returncode == 0, done.stderr[-2000:]
    seen = json.loads(done.stdout.splitlines()[-1])
    assert seen["ready"] == [] and seen["answer"] == []
    assert seen["recording"] == ["rerun"]  # and still no torch, stanza or pybullet



def test_missing_models_are_said_at_start_from_the_parsers_process(tmp_path: Path) -> None:
    from chatbot.backend import SimBackend
    from chatbot.session import BackendError, RerunMode, RerunTarget, SessionEvent

    heard: list[SessionEvent] = []
    errors = threading.Event()

    def emit(event: SessionEvent) -> None:
        heard.append(event)
        if isinstance(event, BackendError):
            errors.set()

    backend = SimBackend(
        world_path=None,
        kb_path=tmp_path / "kb.sqlite",
        rerun=RerunTarget(RerunMode.OFF),
        models=tmp_path / "no-models",
        sim_output=tmp_path / "children.log",
    )
    backend.start(emit)
    try:
        assert errors.wait(240)
    finally:
        backend.shutdown(10.0)
    said = [e.text for e in heard if isinstance(e, BackendError)]
    assert said and "I could not start" in said[0] and "stanza models missing" in said[0]
    assert "semplan models train" in said[0]
