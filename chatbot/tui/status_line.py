"""The status line: where the robot is, what it holds, its step, and what is loading."""

from __future__ import annotations

from textual.content import Content
from textual.widgets import Static

from chatbot.session import RobotStatus

NOT_STARTED = "robot: not started (the conversation says why)"


def describe_status(status: RobotStatus | None, busy: str | None) -> str:
    """Return the status line's text; before any RobotStatus the robot's place is unknown."""
    parts = ["robot: starting" if status is None else f"robot: {status.place}"]
    # What is loading comes second: on a narrow screen the end of the line is cut.
    if busy:
        parts.append(f"⟳ {busy}…")
    if status is not None:
        holding = ", ".join(status.holding) if status.holding else "nothing"
        parts += [f"holding: {holding}", f"step: {status.step or 'idle'}"]
    return " │ ".join(parts)


class StatusLine(Static):
    """One line under the panels, updated from RobotStatus and Busy events."""

    def __init__(self, *, id: str | None = None, classes: str | None = None) -> None:
        super().__init__(Content(describe_status(None, None)), id=id, classes=classes)
        self.robot: RobotStatus | None = None
        self.busy: str | None = None
        self._failed_start = False
        self._text = describe_status(None, None)

    def show_robot(self, status: RobotStatus) -> None:
        self.robot = status
        self._refresh_text()

    def show_idle(self) -> None:
        """The task ended: no step runs, whatever the last status said."""
        if self.robot is not None and self.robot.step is not None:
            self.show_robot(RobotStatus(self.robot.place, self.robot.holding))

    def show_busy(self, what: str | None) -> None:
        self.busy = what
        self._refresh_text()

    def show_failure(self) -> None:
        """Something failed: before the robot was ever there, that was its start (shown
        once nothing is loading any more)."""
        self._failed_start = self.robot is None
        self._refresh_text()

    def _refresh_text(self) -> None:
        text = describe_status(self.robot, self.busy)
        if self.robot is None and not self.busy and self._failed_start:
            text = NOT_STARTED
        if text != self._text:
            self._text = text
            self.update(Content(text), layout=False)  # one row, always
