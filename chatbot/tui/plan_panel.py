"""The plan panel: the steps of the current plan, each marked with how it stands.

A LinesView, like the knowledge panel: a new plan is a list of lines, not a widget per
step, so showing one mounts nothing and lays nothing out again.
"""

from __future__ import annotations

import textwrap
from typing import ClassVar

from textual import events
from textual.geometry import Size

from chatbot.session import StepState, StepView
from chatbot.tui.lines import LinesView

GLYPHS = {
    StepState.PENDING: "·",
    StepState.RUNNING: "▶",
    StepState.DONE: "✓",
    StepState.FAILED: "✗",
    StepState.REPLACED: "↺",
}
NO_PLAN = "No plan yet."
MEANINGS = {
    StepState.PENDING: "to do",
    StepState.RUNNING: "doing now",
    StepState.DONE: "done",
    StepState.FAILED: "failed",
    StepState.REPLACED: "dropped: a new plan took over",
}
LEGEND = "  ".join(f"{GLYPHS[state]} {MEANINGS[state]}" for state in StepState)


LEGEND_LINE = -2
"""The step index of the legend's lines under the plan."""


def step_line(step: StepView) -> str:
    """Return a step as the panel shows it: glyph, number and text."""
    return f"{GLYPHS[step.status]} {step.index + 1}. {step.text}"


class PlanPanel(LinesView, can_focus=True):
    """The steps of the plan shown, or a line saying there is none."""

    BORDER_TITLE = "Plan"
    COMPONENT_CLASSES: ClassVar[set[str]] = {
        *(f"plan--{state}" for state in StepState),
        "plan--empty",
        "plan--legend",
    }

    def __init__(self, *, id: str | None = None, classes: str | None = None) -> None:
        super().__init__(id=id, classes=classes)
        self.tooltip = LEGEND
        self._steps: list[StepView] = []
        self._lines: list[tuple[int, str]] = []
        """What is drawn: (step index or -1 for no plan, text), long steps wrapped."""
        self._first_line: list[int] = []
        self._layout_lines()

    @property
    def steps(self) -> tuple[StepView, ...]:
        return tuple(self._steps)

    def show_plan(self, steps: tuple[StepView, ...]) -> None:
        """Replace the plan shown with ``steps`` (none: say there is no plan)."""
        self._steps = list(steps)
        self._layout_lines()
        self.scroll_to(y=0, animate=False)
        self.refresh()

    def set_state(self, index: int, status: StepState) -> bool:
        """Mark step ``index``; return False if the plan shown has no such step."""
        if not 0 <= index < len(self._steps):
            return False
        old = self._steps[index]
        if old.status is status:
            return True  # a burst of events repeats states: nothing to draw
        new_mark = all(step.status is not status for step in self._steps)
        self._steps[index] = StepView(old.index, old.text, status)
        first = self._first_line[index]
        self._lines[first] = (index, _glyphed(self._steps[index], self._lines[first][1]))
        if new_mark or old.status not in {step.status for step in self._steps}:
            self._layout_lines()  # the legend under the plan names the marks in use
        if status is StepState.RUNNING:
            self._keep_in_sight(first)
        self.refresh()
        return True

    def on_resize(self, _event: events.Resize) -> None:
        self._layout_lines()

    def _keep_in_sight(self, line: int) -> None:
        top, height = self.scroll_offset.y, self.scrollable_content_region.height
        if height > 0 and not top <= line < top + height:
            self.scroll_to(y=max(0, line - height + 1), animate=False)

    def _layout_lines(self) -> None:
        """Wrap each step to the panel's width, continuation lines indented."""
        width = max(self.scrollable_content_region.width, 20)
        lines: list[tuple[int, str]] = []
        self._first_line = []
        for position, step in enumerate(self._steps):
            self._first_line.append(len(lines))
            wrapped = textwrap.wrap(step_line(step), width, subsequent_indent="     ")
            lines += [(position, text) for text in wrapped]
        if lines:
            # what the marks of this plan mean, under it: ↺ is not a symbol people know
            lines.append((LEGEND_LINE, ""))
            used = [state for state in StepState if any(s.status is state for s in self._steps)]
            legend = "  ".join(f"{GLYPHS[state]} {MEANINGS[state]}" for state in used)
            lines += [(LEGEND_LINE, text) for text in textwrap.wrap(legend, width)]
        self._lines = lines or [(-1, NO_PLAN)]
        self.virtual_size = Size(width, len(self._lines))

    def line_at(self, index: int) -> tuple[str, str] | None:
        if not 0 <= index < len(self._lines):
            return None
        step, text = self._lines[index]
        if step == LEGEND_LINE:
            return ("plan--legend", text)
        return ("plan--empty" if step < 0 else f"plan--{self._steps[step].status}", text)


def _glyphed(step: StepView, line: str) -> str:
    """Return a step's first line with the glyph of its state."""
    return GLYPHS[step.status] + line[1:]
