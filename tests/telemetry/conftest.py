"""Keep rerun's analytics and config out of the user's home during these tests.

rerun reads its analytics config from $XDG_CONFIG_HOME/rerun/analytics.json and keeps
data under $XDG_DATA_HOME; with both in a temporary folder it finds no config (a
"first run", which never sends anything) and leaves nothing behind.
"""

from __future__ import annotations

from pathlib import Path

import pytest


@pytest.fixture(autouse=True)
def rerun_home(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    home = tmp_path / "rerun_home"
    for variable, sub in (
        ("XDG_CONFIG_HOME", "config"),
        ("XDG_DATA_HOME", "data"),
        ("XDG_CACHE_HOME", "cache"),
    ):
        (home / sub).mkdir(parents=True)
        monkeypatch.setenv(variable, str(home / sub))
    return home
