"""The shipped files are found from any working folder, one holding a kb/ folder too.

`python -m chatbot` (and `python -c`) put the working folder first on sys.path, so a
folder there named like one of our packages becomes that package by name.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

FIND_SHIPPED = (
    "from kb.world import default_world_path\n"
    "from asp.encoding import encoding_path\n"
    "from sim.body import urdf_path\n"
    "from pathlib import Path\n"
    "print([str(p) for p in (default_world_path(), encoding_path(), urdf_path())"
    " if not Path(p).is_file()])\n"
)


def a_folder_holding(tmp_path: Path, *names: str) -> Path:
    for name in names:
        (tmp_path / name).mkdir()
        (tmp_path / name / "notes.txt").write_text("a person's own files\n", encoding="utf-8")
    return tmp_path


def python(args: list[str], cwd: Path) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "RERUN_ANALYTICS_DIR": str(cwd / "rerun")}
    return subprocess.run(
        [sys.executable, *args], cwd=cwd, env=env, capture_output=True, text=True, timeout=120
    )


def test_python_m_chatbot_in_a_folder_with_a_kb_folder_plans_in_the_default_house(
    tmp_path: Path,
) -> None:
    folder = a_folder_holding(tmp_path, "kb")
    frames = json.dumps([{"action": "bring", "object": "coke", "goal": "speaker"}])
    done = python(["-m", "chatbot", "plan", "--frames", frames], folder)
    assert json.loads(done.stdout)["status"] == "solved", done.stdout + done.stderr


def test_the_world_encoding_and_robot_files_are_found_beside_folders_named_like_packages(
    tmp_path: Path,
) -> None:
    folder = a_folder_holding(tmp_path, "kb", "asp", "sim")
    done = python(["-c", FIND_SHIPPED], folder)
    assert done.returncode == 0 and done.stdout.strip() == "[]", done.stdout + done.stderr
