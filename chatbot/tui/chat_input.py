"""The input line: Enter sends, up/down walk the history, a paste keeps all its lines."""

from __future__ import annotations

from typing import ClassVar

from textual import events
from textual.binding import Binding, BindingType
from textual.widgets import Input

from chatbot.tui.history import InputHistory
from chatbot.tui.messages import ScrollRequested

# The widget's own cap keeps a pasted novel from slowing every keystroke; the chat
# cuts lines far shorter (chatbot.slash.MAX_INPUT_CHARS) and says so.
WIDGET_MAX_CHARS = 20_000


class ChatInput(Input):
    """An Input with history; a multi-line paste arrives as one line."""

    BINDINGS: ClassVar[list[BindingType]] = [
        Binding("up", "history_previous", "Previous line", show=False),
        Binding("down", "history_next", "Next line", show=False),
        # Input would move the cursor; a one-line input has no page to move by
        Binding("pageup", "app.page_conversation(-1)", "Scroll", key_display="PgUp"),
        Binding("pagedown", "app.page_conversation(1)", "Scroll down", show=False),
    ]

    def __init__(self, history: InputHistory, *, id: str | None = None, placeholder: str = ""):
        # select_on_focus off: coming back from a pane, what is typed adds to the line
        super().__init__(
            max_length=WIDGET_MAX_CHARS, id=id, placeholder=placeholder, select_on_focus=False
        )
        self.history = history

    def action_home(self, select: bool = False) -> None:
        if not self.value and not select:
            self.post_message(ScrollRequested(to_end=False))
        else:
            super().action_home(select)

    def action_end(self, select: bool = False) -> None:
        if not self.value and not select:
            self.post_message(ScrollRequested(to_end=True))
        else:
            super().action_end(select)

    def action_history_previous(self) -> None:
        self._show(self.history.previous(self.value))

    def action_history_next(self) -> None:
        self._show(self.history.next())

    def _show(self, line: str) -> None:
        self.value = line
        self.cursor_position = len(line)

    def _on_paste(self, event: events.Paste) -> None:
        # Input keeps only the first line of a paste, and drops a paste that would pass
        # max_length whole; a command pasted from a note often spans lines, and a long
        # paste should arrive cut (the chat says so), not vanish.
        selection = self.selection
        start, end = sorted((selection.start, selection.end))
        room = WIDGET_MAX_CHARS - (len(self.value) - (end - start))
        text = " ".join(event.text.splitlines())[: max(room, 0)]
        if text:
            self.replace(text, start, end)
        event.stop()
        event.prevent_default()  # Input's own handler would paste the first line again
