"""The app's own Textual messages: small dataclasses, posted up from widgets and the bridge."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from textual.message import Message

if TYPE_CHECKING:
    from chatbot.tui.bridge import EventBridge


@dataclass
class SessionEventsWaiting(Message):
    """The backend emitted events; the handler takes them from ``bridge`` in order."""

    bridge: EventBridge


@dataclass
class ChoicePicked(Message):
    """The person picked one of the choices the robot offered (by key or click)."""

    text: str


@dataclass
class ScrollRequested(Message):
    """Home or End on an empty input line: the conversation goes to its top or end."""

    to_end: bool
