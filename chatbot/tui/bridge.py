"""From the backend's worker thread to the UI: SessionEvents in, Textual messages out.

The backend may emit far faster than the screen refreshes. Events queue here and one
message at a time tells the app to take them all, so a burst costs one wake-up of the
event loop instead of one per event, and none is lost or reordered. ``coalesce`` then
drops what a later event of the same burst overwrites on screen anyway.
"""

from __future__ import annotations

import threading
from collections import deque

from textual.message_pump import MessagePump

from chatbot.session import (
    SESSION_EVENT_TYPES,
    KnowledgeShown,
    PlanShown,
    RobotStatus,
    SessionEvent,
    StepStateChanged,
)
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


def coalesce(events: tuple[SessionEvent, ...]) -> tuple[SessionEvent, ...]:
    """Return ``events`` without those a later one in the burst makes invisible.

    Kept, in their order: every line of conversation (RobotSaid, BackendError, TaskEnded)
    and Busy; the last RobotStatus and KnowledgeShown; the last PlanShown and, after it,
    the last state of each step. A burst with no overwrites comes back unchanged.
    """
    last_plan = max((i for i, e in enumerate(events) if isinstance(e, PlanShown)), default=-1)
    last_status = max((i for i, e in enumerate(events) if isinstance(e, RobotStatus)), default=-1)
    last_knowledge = max(
        (i for i, e in enumerate(events) if isinstance(e, KnowledgeShown)), default=-1
    )
    last_step_state = {
        e.index: i
        for i, e in enumerate(events)
        if isinstance(e, StepStateChanged) and i > last_plan
    }
    kept_steps = set(last_step_state.values())
    return tuple(
        event
        for i, event in enumerate(events)
        if not (
            (isinstance(event, PlanShown) and i != last_plan)
            or (isinstance(event, StepStateChanged) and i not in kept_steps)
            or (isinstance(event, RobotStatus) and i != last_status)
            or (isinstance(event, KnowledgeShown) and i != last_knowledge)
        )
    )
