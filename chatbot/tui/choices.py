"""The choices the robot offers with a question: click one, or press its number."""

from __future__ import annotations

from typing import ClassVar

from textual import events
from textual.binding import Binding, BindingType
from textual.containers import HorizontalGroup
from textual.content import Content
from textual.widget import Widget
from textual.widgets import Button

from chatbot.tui.messages import ChoicePicked

MAX_KEYED_CHOICES = 9
BUTTON_EXTRA = 4
"""Columns a compact button takes beyond its label: its padding and the gap after it."""


class ChoiceButton(Button):
    """One choice; ``number`` is what the person presses for it (1 for the first)."""

    def __init__(self, number: int, choice: str) -> None:
        # No id: a bar offered new choices mounts their buttons before the old ones go.
        super().__init__(Content(f"{number} {choice}"), compact=True)
        self.number = number


class ChoiceBar(HorizontalGroup):
    """A row of buttons, one per choice; hidden while there is no question."""

    BINDINGS: ClassVar[list[BindingType]] = [
        Binding(str(n), f"pick({n})", show=False) for n in range(1, MAX_KEYED_CHOICES + 1)
    ]

    def __init__(self, *, id: str | None = None, classes: str | None = None) -> None:
        super().__init__(id=id, classes=classes)
        self.choices: tuple[str, ...] = ()
        self.display = False

    def offer(self, choices: tuple[str, ...]) -> None:
        """Show ``choices`` as buttons, replacing any shown; none hides the bar."""
        self.choices = choices
        self.remove_children()
        self.mount_all(ChoiceButton(n, choice) for n, choice in enumerate(choices, 1))
        self.display = bool(choices)
        self._arrange()

    def on_resize(self, _event: events.Resize) -> None:
        self._arrange()

    def _arrange(self) -> None:
        """Stack the buttons when a row of them would not fit (none falls off the edge)."""
        room = self.parent.size.width if isinstance(self.parent, Widget) else 0
        row = sum(len(f"{n} {c}") + BUTTON_EXTRA for n, c in enumerate(self.choices, 1))
        self.set_class(room > 0 and row + 2 > room, "-stacked")

    def clear(self) -> None:
        if self.choices:
            self.offer(())

    def action_pick(self, number: int) -> None:
        if 1 <= number <= len(self.choices):
            self.post_message(ChoicePicked(self.choices[number - 1]))

    def on_button_pressed(self, event: Button.Pressed) -> None:
        event.stop()
        if isinstance(event.button, ChoiceButton):
            self.action_pick(event.button.number)
