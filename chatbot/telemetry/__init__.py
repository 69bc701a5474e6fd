"""Telemetry: the sim and the executive logged to rerun (.rrd files or a live viewer).

Only this package imports rerun (tests/test_layering.py). ``open_recorder(mode)`` makes
a Recorder for a ``--rerun`` option; its ``log_frame`` is the sim's frame sink and
``executive_listener`` logs the executive's events to the same recording.
"""

from __future__ import annotations

from chatbot.telemetry.executive import ExecutiveRecorder, executive_listener
from chatbot.telemetry.recorder import Recorder, RecorderError, open_recorder

__all__ = ["ExecutiveRecorder", "Recorder", "RecorderError", "executive_listener", "open_recorder"]
