"""What the chat remembers between runs besides the input history: the chosen theme.

A small JSON file ($XDG_STATE_HOME/semplan/chat.json). One that is missing, damaged or
not writable means the defaults, never a chat that fails to start.
"""

from __future__ import annotations

import contextlib
import json
from pathlib import Path


def load_theme(path: Path) -> str | None:
    """Return the theme saved at ``path``, or None."""
    try:
        saved = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    theme = saved.get("theme") if isinstance(saved, dict) else None
    return theme if isinstance(theme, str) and theme else None


def save_theme(path: Path, theme: str) -> None:
    """Remember ``theme`` at ``path`` (written whole, then moved into place)."""
    with contextlib.suppress(OSError):
        path.parent.mkdir(parents=True, exist_ok=True)
        partial = path.with_suffix(".tmp")
        partial.write_text(json.dumps({"theme": theme}) + "\n", encoding="utf-8")
        partial.replace(path)
