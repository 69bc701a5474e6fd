"""From the backend's worker thread to the UI: SessionEvents in, Textual messages out.

The backend may emit far faster than the screen refreshes. Events queue here and one
message at a time tells the app to take them all, so a burst costs one wake-up of the
event loop instead of one per event, and none is lost or reordered.
"""

from __future__ import annotations

import threading
from collections import deque

from textual.message_pump import MessagePump

from chatbot.session import SESSION_EVENT_TYPES, SessionEvent
from chatbot.tui.messages import SessionEventsWaiting


class EventBridge:
    """Thread-safe: ``emit`` from any thread, ``take`` on the UI thread."""

    def __init__(self, target: MessagePump) -> None:
        self._target = target
        self._lock = threading.Lock()
        self._pending: deque[SessionEvent] = deque()
        self._posted = False

    def emit(self, event: SessionEvent) -> None:
        """Queue ``event`` for the UI; raise TypeError for anything but a SessionEvent."""
        if not isinstance(event, SESSION_EVENT_TYPES):
            raise TypeError(f"not a SessionEvent: {event!r}")
        with self._lock:
            self._pending.append(event)
            if self._posted:
                return
            self._posted = True
        try:
            delivered = self._target.post_message(SessionEventsWaiting(self))
        except RuntimeError:  # the app's loop closed under us: it is quitting
            delivered = False
        if not delivered:
            with self._lock:
                self._pending.clear()
                self._posted = False

    def take(self) -> tuple[SessionEvent, ...]:
        """Return the events queued so far, oldest first, and empty the queue."""
        with self._lock:
            events = tuple(self._pending)
            self._pending.clear()
            self._posted = False
        return events
