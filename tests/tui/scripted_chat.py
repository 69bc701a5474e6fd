"""Run the chat on the scripted test backend in this terminal (scripts/tmux_check.sh).

    python tests/tui/scripted_chat.py

It stands in for `semplan chat` until a real backend exists, and lets the terminal
check run offline in a second.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from tui_scripted_backend import ScriptedBackend  # noqa: E402

from chatbot.app import make_app  # noqa: E402


def main() -> int:
    app = make_app(ScriptedBackend())
    try:
        app.run()
    finally:
        app.shutdown_backend()
    print("scripted chat ended")
    return app.return_code or 0


if __name__ == "__main__":
    sys.exit(main())
