"""Telemetry: the sim and the executive logged to rerun (.rrd files or a live viewer).

Only this package imports rerun (tests/test_layering.py). ``open_recorder(mode)`` makes
a Recorder for a ``--rerun`` option; its ``log_frame`` is the sim's frame sink and
``executive_listener`` logs the executive's events to the same recording; a
KnowledgeRecorder draws beliefs and assumptions in the house, and every recording
carries ``default_blueprint()``, the layout the viewer opens on. ``recording_emit``
logs the chat's robot lines, ``Recorder.log_person`` the person's.
"""

from __future__ import annotations

from chatbot.telemetry.dialogue import recording_emit
from chatbot.telemetry.executive import ExecutiveRecorder, executive_listener
from chatbot.telemetry.knowledge import KnowledgeRecorder
from chatbot.telemetry.layout import default_blueprint
from chatbot.telemetry.recorder import Recorder, RecorderError, open_recorder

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
