"""The conversation in the recording: what the person typed and what the robot said.

The chat's backend hands every session event to one ``emit``; ``recording_emit`` puts
a recorder in front of it, so each robot line is logged as it is shown, on the same
timelines as the robot's frames. The person's lines are logged by the backend as it
takes them (``Recorder.log_person``).
"""

from __future__ import annotations

from collections.abc import Callable

from chatbot.session import BackendError, RobotSaid, SessionEvent, TaskEnded
from chatbot.telemetry.recorder import Recorder

Emit = Callable[[SessionEvent], None]


def recording_emit(recorder: Recorder, emit: Emit) -> Emit:
    """Return an emit that logs each robot line to ``recorder``, then passes it on.

    The lines are those the conversation shows on the robot's side: what it says, how
    a task ended (a warning when it failed) and errors.
    """

    def emit_and_record(event: SessionEvent) -> None:
        if isinstance(event, RobotSaid):
            recorder.log_robot(event.text)
        elif isinstance(event, TaskEnded):
            recorder.log_robot(event.text, warning=not event.success)
        elif isinstance(event, BackendError):
            recorder.log_robot(event.text, warning=True)
        emit(event)

    return emit_and_record
