"""Telemetry: the sim and the executive logged to rerun (.rrd files or a live viewer).

Only this package imports rerun (tests/test_layering.py). ``open_recorder(mode)`` makes
a Recorder for a ``--rerun`` option; its ``log_frame`` is the sim's frame sink and
``executive_listener`` logs the executive's events to the same recording; a
KnowledgeRecorder draws beliefs and assumptions in the house, and every recording
carries ``default_blueprint()``, the layout the viewer opens on. ``recording_emit``
logs the chat's robot lines, ``Recorder.log_person`` the person's; ``LateRecording``
(late.py) takes all of it before the recording is open.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from chatbot.telemetry.dialogue import recording_emit
    from chatbot.telemetry.executive import ExecutiveRecorder, executive_listener
    from chatbot.telemetry.knowledge import KnowledgeRecorder
    from chatbot.telemetry.layout import default_blueprint
    from chatbot.telemetry.recorder import Recorder, RecorderError, open_recorder

# Loaded on first use (PEP 562): importing chatbot.telemetry.late, or this package's
# name, must not import rerun (1-2 s) before the chat's first answer.
_HOMES = {
    "ExecutiveRecorder": "chatbot.telemetry.executive",
    "KnowledgeRecorder": "chatbot.telemetry.knowledge",
    "Recorder": "chatbot.telemetry.recorder",
    "RecorderError": "chatbot.telemetry.recorder",
    "default_blueprint": "chatbot.telemetry.layout",
    "executive_listener": "chatbot.telemetry.executive",
    "open_recorder": "chatbot.telemetry.recorder",
    "recording_emit": "chatbot.telemetry.dialogue",
}

__all__ = [
    "ExecutiveRecorder",
    "KnowledgeRecorder",
    "Recorder",
    "RecorderError",
    "default_blueprint",
    "executive_listener",
    "open_recorder",
    "recording_emit",
]


def __getattr__(name: str) -> Any:
    home = _HOMES.get(name)
    if home is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(home), name)
