"""The plan panel: the steps of the current plan, each marked with how it stands."""

from __future__ import annotations

from textual.containers import VerticalScroll
from textual.content import Content
from textual.widgets import Static

from chatbot.session import StepState, StepView

GLYPHS = {
    StepState.PENDING: "·",
    StepState.RUNNING: "▶",
    StepState.DONE: "✓",
    StepState.FAILED: "✗",
    StepState.REPLACED: "↺",
}


class StepRow(Static):
    """One step: glyph, number and text; its CSS class is its state."""

    def __init__(self, step: StepView) -> None:
        super().__init__()
        self.step = step
        self.show(step.status)

    def show(self, status: StepState) -> None:
        if status is self.step.status and self.has_class(f"-{status}"):
            return  # a restyle costs milliseconds; a burst repeats states
        self.remove_class(*(f"-{state}" for state in StepState))
        self.add_class(f"-{status}")
        self.step = StepView(self.step.index, self.step.text, status)
        # Only the glyph changes, so the row keeps its size: no relayout needed.
        text = Content(f"{GLYPHS[status]} {self.step.index + 1}. {self.step.text}")
        self.update(text, layout=not self.is_mounted)


class PlanPanel(VerticalScroll, can_focus=False):
    """The steps of the plan shown, or a line saying there is none."""

    BORDER_TITLE = "Plan"

    def __init__(self, *, id: str | None = None, classes: str | None = None) -> None:
        super().__init__(id=id, classes=classes)
        self._rows: list[StepRow] = []

    @property
    def steps(self) -> tuple[StepView, ...]:
        return tuple(row.step for row in self._rows)

    def compose_empty(self) -> Static:
        return Static("No plan yet.", classes="empty")

    def on_mount(self) -> None:
        self.mount(self.compose_empty())

    def show_plan(self, steps: tuple[StepView, ...]) -> None:
        """Replace the plan shown with ``steps`` (none: say there is no plan)."""
        self.remove_children()
        self._rows = [StepRow(step) for step in steps]
        self.mount_all(self._rows or [self.compose_empty()])

    def set_state(self, index: int, status: StepState) -> bool:
        """Mark step ``index``; return False if the plan shown has no such step."""
        if not 0 <= index < len(self._rows):
            return False
        row = self._rows[index]
        row.show(status)
        if status is StepState.RUNNING and row.is_mounted:
            self.scroll_to_widget(row, animate=False)
        return True
