"""`semplan chat`: the Textual app. Thin: layout, bindings, and routing to the widgets.

The robot's session lives behind a ``ChatBackend`` (chatbot/session.py) that runs in
its own thread; its events arrive through an ``EventBridge`` as messages, and the
person's lines and commands go to it as method calls that return at once.
"""

from __future__ import annotations

import asyncio
import contextlib
import threading
import time
from collections.abc import Callable, Iterable
from functools import partial
from pathlib import Path
from typing import ClassVar

from textual import events, on
from textual.app import App, ComposeResult, SystemCommand
from textual.binding import Binding, BindingType
from textual.containers import Horizontal, Vertical
from textual.screen import Screen
from textual.theme import Theme
from textual.widgets import Footer, Input

from chatbot import slash
from chatbot.session import (
    BackendError,
    Busy,
    ChatBackend,
    KnowledgeShown,
    PlanShown,
    RobotSaid,
    RobotStatus,
    SessionEvent,
    StepStateChanged,
    TaskEnded,
    describe_error,
)
from chatbot.tui.bridge import EventBridge, coalesce
from chatbot.tui.chat_input import ChatInput
from chatbot.tui.choices import ChoiceBar
from chatbot.tui.conversation import Conversation, Speaker, Tone
from chatbot.tui.history import InputHistory
from chatbot.tui.knowledge_panel import KnowledgePanel
from chatbot.tui.messages import ChoicePicked, ScrollRequested, SessionEventsWaiting
from chatbot.tui.plan_panel import LEGEND, PlanPanel
from chatbot.tui.prefs import load_theme, save_theme
from chatbot.tui.status_line import StatusLine

WELCOME = 'Tell the robot what to do, for example "bring me a coke". /help lists the commands.'
UPDATE_INTERVAL_S = 0.05
"""The screen shows the backend's news at most this often (20 times a second)."""
SHUTDOWN_GRACE_S = 1.0
"""How long past its own timeout a backend's shutdown may take before the app leaves."""
LOADING_WORDS = ("loading", "building", "opening")
"""What the backend says it is busy with before it can answer (not a task it works on)."""
TYPED_AHEAD_ENTER = "ctrl+j"
"""A line typed before the chat took the terminal ends in a newline, not Enter's return."""
HISTORY_FILE = "history"
PREFS_FILE = "chat.json"
HISTORY_LINES = 500
"""Lines the input history keeps, across runs."""
KB_LISTING_LIMIT = 12
"""/kb lists this many beliefs and assumptions in the chat; the panel shows them all."""


class SemplanApp(App[None]):
    """The chat with the robot: conversation and input, plan and knowledge panels."""

    TITLE = "semplan"
    CSS_PATH = "tui/semplan.tcss"
    HORIZONTAL_BREAKPOINTS = [
        (0, "-narrow"),
        (100, "-normal"),
        (140, "-wide"),
    ]
    BINDINGS: ClassVar[list[BindingType]] = [
        Binding("escape", "stop_task", "Stop"),
        Binding("f1", "help", "Help"),
        Binding("f2", "toggle_plan", "Plan"),
        Binding("f3", "toggle_knowledge", "Knowledge"),
        # priority: the screen binds tab too, unshown; this one the footer shows
        Binding("tab", "focus_next", "Pane", priority=True),
        Binding("shift+tab", "focus_previous", "Previous pane", show=False, priority=True),
        Binding("pageup", "page_conversation(-1)", "Scroll", key_display="PgUp"),
        Binding("pagedown", "page_conversation(1)", "Scroll down", show=False),
        # priority: before the screen's own ctrl+c, which copies an empty selection
        # (a click) as nothing and stops there
        Binding("ctrl+c", "copy", "Copy", show=False, priority=True),
        Binding("ctrl+q", "quit", "Quit", priority=True),
    ]
    HELP_KEYS = (
        ("PgUp/PgDn", "scroll the conversation (or the pane in focus)"),
        ("Home/End", "top or end of the conversation (input empty, or pane in focus)"),
        ("Tab", "next pane: plan, knowledge, conversation, back to the input"),
        ("ctrl+c", "copy the text selected (drag the mouse over it), else the robot's last line"),
        ("ctrl+p", "command palette: save, reset, another world, the theme, and more"),
        ("up/down", "earlier lines you typed"),
    )

    def __init__(
        self,
        backend: ChatBackend,
        *,
        shutdown_timeout_s: float = 5.0,
        state_dir: Path | None = None,
    ) -> None:
        """``state_dir``: where the input history and the theme are kept (None: nowhere)."""
        super().__init__()
        self.backend = backend
        self.shutdown_timeout_s = shutdown_timeout_s
        self._prefs = None if state_dir is None else state_dir / PREFS_FILE
        self.history = InputHistory(
            HISTORY_LINES, None if state_dir is None else state_dir / HISTORY_FILE
        )
        self.bridge = EventBridge(self)
        self._busy: list[str] = []
        self._next_update = 0.0
        self._shutdown_lock = threading.Lock()
        self._shut_down = False
        self._quitting = False
        self._leaving = False
        self._replace_asked: Path | None = None
        self._told_loading = False
        self._heard_backend = False
        """Whether any news came from the backend yet."""
        self._found_words = ""
        self._found_before = 0
        """/find again with the same words goes to the match before this entry."""
        """The file /save was told exists: saving to it again replaces it."""
        self.shutdown_clean = True
        """False once the backend failed to shut down, or overran its time."""

    def compose(self) -> ComposeResult:
        with Horizontal(id="main"):
            with Vertical(id="chat"):
                yield Conversation(id="conversation")
                yield ChoiceBar(id="choices")
                yield ChatInput(self.history, id="input", placeholder="Tell the robot…")
            with Vertical(id="side"):
                yield PlanPanel(id="plan")
                yield KnowledgePanel(id="knowledge")
        yield StatusLine(id="status")
        yield Footer(compact=True)

    def on_mount(self) -> None:
        if self._prefs is not None:
            saved = load_theme(self._prefs)
            if saved in self.available_themes:
                self.theme = saved
            self.theme_changed_signal.subscribe(self, self._remember_theme)
        self.query_one(Conversation).add(Speaker.NOTE, WELCOME)
        self.query_one(ChatInput).focus()
        # Paint the first screen before the backend starts loading anything.
        self.call_after_refresh(self._call, "start the robot", self.backend.start, self.bridge.emit)

    def _remember_theme(self, theme: Theme) -> None:
        if self._prefs is not None:
            save_theme(self._prefs, theme.name)

    # -- from the backend ------------------------------------------------------------

    def on_session_events_waiting(self, message: SessionEventsWaiting) -> None:
        # At most one update per UPDATE_INTERVAL_S: a robot reporting a thousand times a
        # second then costs a few frames, and coalesce() drops what a frame would hide.
        wait_s = self._next_update - time.monotonic()
        if wait_s > 0:
            self.set_timer(wait_s, partial(self._show_waiting_events, message.bridge))
        else:
            self._show_waiting_events(message.bridge)

    def _show_waiting_events(self, bridge: EventBridge) -> None:
        mounted = bool(self.query(Conversation)) and bool(self.query(StatusLine))
        if not self._leaving and not mounted:
            # the backend starts before the screen is up: its first events wait for it
            self.set_timer(UPDATE_INTERVAL_S, partial(self._show_waiting_events, bridge))
            return
        self._next_update = time.monotonic() + UPDATE_INTERVAL_S
        events = coalesce(bridge.take())
        if self._leaving:
            return  # the widgets are going away; the backend's last words go with them
        for event in events:
            self.apply_event(event)

    def apply_event(self, event: SessionEvent) -> None:
        """Show one backend event in the widget it belongs to."""
        self._heard_backend = True
        conversation = self.query_one(Conversation)
        match event:
            case RobotSaid(text=text, choices=()):
                conversation.add(Speaker.ROBOT, text)
            case RobotSaid(text=text, choices=choices):
                conversation.add_question(text, choices)
                self.query_one(ChoiceBar).offer(choices)
            case PlanShown(steps=steps):
                self.query_one(PlanPanel).show_plan(steps)
            case StepStateChanged(index=index, status=status):
                if not self.query_one(PlanPanel).set_state(index, status):
                    self.log.warning(f"no step {index} in the plan shown")
            case KnowledgeShown(beliefs=beliefs, assumptions=assumptions):
                self.query_one(KnowledgePanel).show(beliefs, assumptions)
            case RobotStatus():
                self.query_one(StatusLine).show_robot(event)
            case BackendError(text=text):
                conversation.add(Speaker.ERROR, text)
                self.query_one(StatusLine).show_failure()
            case Busy(is_busy=is_busy, what=what):
                self._show_busy(is_busy, what)
            case TaskEnded(success=success, text=text):
                conversation.add(Speaker.ROBOT, text, Tone.SUCCESS if success else Tone.FAILURE)
                self.query_one(ChoiceBar).clear()
                self.query_one(StatusLine).show_idle()

    def _show_busy(self, is_busy: bool, what: str) -> None:
        if is_busy:
            self._busy.append(what)
            self._told_loading = False
        elif what in self._busy:
            self._busy.remove(what)
        elif not what:
            self._busy.clear()
        self.query_one(StatusLine).show_busy(", ".join(self._busy) or None)

    # -- from the person -------------------------------------------------------------

    @on(Input.Submitted, "#input")
    def read_input(self, event: Input.Submitted) -> None:
        event.input.clear()
        line = slash.read_line(event.value)
        conversation = self.query_one(Conversation)
        conversation.show_end()
        match line:
            case slash.Rejected(reply=reply):
                conversation.add(Speaker.NOTE, reply)
            case slash.Utterance(text=text, note=note):
                self.history.add(text)
                choices = self.query_one(ChoiceBar).choices
                self.say(slash.resolve_answer(text, choices))
                if note:
                    conversation.add(Speaker.NOTE, note)
                self._say_when_it_will_answer()
            case slash.SlashCommand():
                self.history.add(_command_text(line))
                conversation.add(Speaker.USER, _command_text(line))
                self.run_command(line)

    def _say_when_it_will_answer(self) -> None:
        # A line typed while the models load waits its turn; say so once, not a silence.
        loading = [what for what in self._busy if what.startswith(LOADING_WORDS)]
        if not self._heard_backend:  # typed before the screen was up: nothing started yet
            loading = ["starting"]
        if loading and not self._told_loading:
            self._told_loading = True
            self.query_one(Conversation).add(
                Speaker.NOTE,
                f"The robot is still {_and_list(loading)}; it will answer as soon as it can.",
            )

    @on(ChoicePicked)
    def pick_choice(self, event: ChoicePicked) -> None:
        self.query_one(Conversation).show_end()
        self.say(event.text)
        self.query_one(ChatInput).focus()

    def say(self, text: str) -> None:
        """Show the person's line and hand it to the backend; a question is then answered."""
        self.query_one(Conversation).add(Speaker.USER, text)
        self.query_one(ChoiceBar).clear()
        self._call("pass that on", self.backend.submit, text)

    def run_command(self, line: slash.SlashCommand) -> None:
        """Carry out a /command."""
        match line.command:
            case slash.Command.HELP:
                self.action_help()
            case slash.Command.STOP:
                self.action_stop_task()
            case slash.Command.WHY:
                self._call("ask why", self.backend.explain)
            case slash.Command.KB:
                self._show_knowledge()
            case slash.Command.SAVE:
                self._save(Path(line.argument or "").expanduser())
            case slash.Command.RESET:
                self._start_over()
                self._call("reset", self.backend.reset)
            case slash.Command.WORLD:
                self._load_world(Path(line.argument or "").expanduser())
            case slash.Command.FIND:
                self._find(line.argument or "")
            case slash.Command.QUIT:
                self.run_worker(self.action_quit(), exclusive=True, group="quit")

    def _find(self, words: str) -> None:
        """Scroll to the newest earlier line with ``words``; again, to the one before."""
        conversation = self.query_one(Conversation)
        asked = len(conversation.entries()) - 1  # the /find line itself, just shown
        entries = conversation.entries()
        found = [i for i in conversation.find(words) if i < asked and not _is_find(entries[i][1])]
        if words != self._found_words:
            self._found_words, self._found_before = words, asked
        earlier = [i for i in found if i < self._found_before]
        if not found:
            conversation.add(Speaker.NOTE, f"Nothing said so far has {words!r} in it.")
            return
        target = earlier[-1] if earlier else found[-1]  # past the oldest: round again
        self._found_before = target
        conversation.scroll_to_entry(target)
        where = len(found) - found.index(target)
        self.notify(f"{words!r}: match {where} of {len(found)}, newest first", timeout=3)

    def _save(self, path: Path) -> None:
        """Save the transcript; a file already there is replaced only when asked twice."""
        conversation = self.query_one(Conversation)
        if path.is_dir():
            conversation.add(Speaker.NOTE, f"{path} is a folder; /save takes a file name.")
            return
        if path.exists() and self._replace_asked != path.resolve():
            self._replace_asked = path.resolve()
            conversation.add(
                Speaker.NOTE,
                f"{path} already exists. Type /save {path} again to replace it, "
                "or save under another name.",
            )
            return
        self._replace_asked = None
        self._call(f"save {path}", self.backend.save_transcript, path)

    def _load_world(self, path: Path) -> None:
        conversation = self.query_one(Conversation)
        if not path.is_file():
            conversation.add(Speaker.NOTE, f"There is no world file at {path}.")
            return
        # The plan stays until the backend has built the new house: a file that does not
        # load leaves the session as it was, and the backend says why.
        self.query_one(ChoiceBar).clear()
        conversation.add(Speaker.NOTE, f"Loading {path}…")
        self._call(f"load {path}", self.backend.load_world, path.resolve())

    def _start_over(self) -> None:
        self.query_one(ChoiceBar).clear()
        self.query_one(PlanPanel).show_plan(())
        self.query_one(Conversation).add(Speaker.NOTE, "Starting over.")

    def _show_knowledge(self) -> None:
        panel = self.query_one(KnowledgePanel)
        panel.display = True
        self._sync_side()
        conversation = self.query_one(Conversation)
        conversation.add(Speaker.ROBOT, _listing("I believe", panel.beliefs))
        conversation.add(Speaker.ROBOT, _listing("I assume", panel.assumptions))

    def _call(self, what: str, method: Callable[..., None], *args: object) -> None:
        # A backend that raises instead of emitting BackendError costs a line, not the app.
        try:
            method(*args)
        except Exception as error:
            self.query_one(Conversation).add(
                Speaker.ERROR, f"Could not {what}: {describe_error(error)}"
            )

    # -- actions ---------------------------------------------------------------------

    def action_stop_task(self) -> None:
        self.query_one(Conversation).add(Speaker.NOTE, "Stopping the task.")
        self._call("stop the task", self.backend.stop_task)

    def action_help(self) -> None:
        shown = tuple(
            (self.get_key_display(b), b.description.lower())
            for b in self.BINDINGS
            if isinstance(b, Binding) and b.show and b.key not in ("tab", "pageup")
        )
        keys = shown + self.HELP_KEYS
        lines = (*slash.help_lines(keys), f"The plan's marks: {LEGEND}.")
        self.query_one(Conversation).add(Speaker.NOTE, "\n".join(lines))

    def action_page_conversation(self, direction: int) -> None:
        conversation = self.query_one(Conversation)
        if direction < 0:
            conversation.scroll_page_up(animate=False)
        else:
            conversation.scroll_page_down(animate=False)

    @on(ScrollRequested)
    def scroll_conversation(self, event: ScrollRequested) -> None:
        conversation = self.query_one(Conversation)
        if event.to_end:
            conversation.scroll_end(animate=False)
        else:
            conversation.scroll_home(animate=False)

    def action_copy(self) -> None:
        """Copy what is selected in the input or on the screen, else the robot's last line."""
        focused = self.focused
        text = (
            (focused.selected_text if isinstance(focused, Input) else "")
            or self.screen.get_selected_text()
            or self.query_one(Conversation).last_from(Speaker.ROBOT)
        )
        if not text:
            self.notify("Nothing to copy yet.", timeout=3)
            return
        self.copy_to_clipboard(text)
        shown = text if len(text) <= 60 else text[:57] + "…"
        self.notify(f"Copied: {shown}", timeout=3)

    async def on_key(self, event: events.Key) -> None:
        # Typing while a pane has focus goes to the input line, as in a chat app. So does
        # what was typed before the screen was up: it reached the screen before anything
        # had focus, and comes here with the input focused; its Enter is a newline.
        focused = self.focused
        chat_input = self.query_one(ChatInput)
        early = focused is chat_input
        if event.key == TYPED_AHEAD_ENTER and early and chat_input.value.strip():
            event.stop()
            await chat_input.action_submit()
        elif early and event.key in ("up", "down"):  # the history, asked for at once
            event.stop()
            if event.key == "up":
                chat_input.action_history_previous()
            else:
                chat_input.action_history_next()
        elif (
            event.is_printable
            and event.character
            and (early or isinstance(focused, Conversation | PlanPanel | KnowledgePanel))
        ):
            # at once, not focus()'s next turn: the keys typed after this one (the Enter
            # of a line typed fast, or pasted) must reach the input, not the pane
            self.screen.set_focus(chat_input)
            chat_input.insert_text_at_cursor(event.character)
            event.stop()

    def action_toggle_plan(self) -> None:
        self._toggle(self.query_one(PlanPanel))

    def action_toggle_knowledge(self) -> None:
        self._toggle(self.query_one(KnowledgePanel))

    def _toggle(self, panel: PlanPanel | KnowledgePanel) -> None:
        panel.display = not panel.display
        self._sync_side()

    def _sync_side(self) -> None:
        side = self.query_one("#side", Vertical)
        side.display = self.query_one(PlanPanel).display or self.query_one(KnowledgePanel).display

    async def action_quit(self) -> None:
        """Stop the robot (off the UI thread, so the screen says so), then leave."""
        if self._quitting:
            return
        self._quitting = True
        self.query_one(Conversation).add(Speaker.NOTE, "Stopping the robot and leaving…")
        finished = asyncio.Event()
        loop = asyncio.get_running_loop()

        def shut_down() -> None:
            try:
                self.shutdown_backend()
            finally:
                # the app may have ended another way meanwhile (its loop closed): then
                # nobody waits for this any more
                with contextlib.suppress(RuntimeError):
                    loop.call_soon_threadsafe(finished.set)

        # A daemon thread: a backend that never returns must not keep the process alive.
        threading.Thread(target=shut_down, name="semplan-shutdown", daemon=True).start()
        try:
            await asyncio.wait_for(finished.wait(), self.shutdown_timeout_s + SHUTDOWN_GRACE_S)
        except TimeoutError:
            self.shutdown_clean = False
        self._leaving = True
        self.exit()

    def shutdown_backend(self) -> None:
        """Shut the backend down once, whichever way the app ends; any thread."""
        with self._shutdown_lock:
            if self._shut_down:
                return
            self._shut_down = True
        try:
            self.backend.shutdown(self.shutdown_timeout_s)
        except Exception as error:
            self.shutdown_clean = False
            self.log.error(f"backend shutdown failed: {describe_error(error)}")

    def on_unmount(self) -> None:
        self._leaving = True
        self.shutdown_backend()

    def get_system_commands(self, screen: Screen[object]) -> Iterable[SystemCommand]:
        yield from super().get_system_commands(screen)
        yield SystemCommand("Stop task", "Stop what the robot is doing", self.action_stop_task)
        yield SystemCommand(
            "Why",
            "Ask the robot what it is doing and why",
            lambda: self._call("ask why", self.backend.explain),
        )
        yield SystemCommand(
            "Knowledge", "List what the robot believes and assumes", self._show_knowledge
        )
        yield SystemCommand("Toggle plan panel", "Show or hide the plan", self.action_toggle_plan)
        yield SystemCommand(
            "Toggle knowledge panel", "Show or hide the knowledge", self.action_toggle_knowledge
        )
        yield SystemCommand("Help", "List the chat commands and keys", self.action_help)
        yield SystemCommand(
            "Save the conversation",
            "Save this session as a transcript `semplan replay` runs (type the file name)",
            partial(self._prefill, "/save "),
        )
        yield SystemCommand(
            "Load another world",
            "Start again in another world file (type its name)",
            partial(self._prefill, "/world "),
        )
        yield SystemCommand(
            "Reset", "Forget this session and start again in the same world", self._reset
        )

    def _prefill(self, text: str) -> None:
        """Put a /command that needs a file in the input line, for the person to finish."""
        chat_input = self.query_one(ChatInput)
        chat_input.value = text
        chat_input.cursor_position = len(text)
        chat_input.focus()

    def _reset(self) -> None:
        self.query_one(Conversation).add(Speaker.USER, "/reset")
        self.run_command(slash.SlashCommand(slash.Command.RESET))


def _and_list(items: list[str]) -> str:
    """Return "a", "a and b", or "a, b and c"."""
    return items[0] if len(items) == 1 else f"{', '.join(items[:-1])} and {items[-1]}"


def _is_find(text: str) -> bool:
    return text.startswith(f"/{slash.Command.FIND} ")


def _command_text(line: slash.SlashCommand) -> str:
    return f"/{line.command}" + (f" {line.argument}" if line.argument else "")


def _listing(lead: str, lines: tuple[str, ...]) -> str:
    if not lines:
        return f"{lead} nothing yet."
    shown = "; ".join(lines[:KB_LISTING_LIMIT])
    more = len(lines) - KB_LISTING_LIMIT
    tail = f"; and {more} more (see the Knowledge panel)." if more > 0 else "."
    return f"{lead}: {shown}{tail}"


def make_app(
    backend: ChatBackend, *, shutdown_timeout_s: float = 5.0, state_dir: Path | None = None
) -> SemplanApp:
    """Return the chat app driving ``backend`` (it is started once the screen shows);
    with ``state_dir`` it keeps the input history and the theme there between runs."""
    return SemplanApp(backend, shutdown_timeout_s=shutdown_timeout_s, state_dir=state_dir)
