"""The keyboard: Tab through the panes, scroll with keys, copy a line; the conversation
folds repeats and takes a new theme on its old lines."""

from __future__ import annotations

from textual import events
from textual.pilot import Pilot
from textual.widget import Widget
from tui_helpers import lines_from, wait_until
from tui_scripted_backend import ScriptedBackend

from chatbot.app import SemplanApp, make_app
from chatbot.session import Emit, PlanShown, StepState, StepView
from chatbot.tui.chat_input import ChatInput
from chatbot.tui.conversation import Conversation, Speaker
from chatbot.tui.knowledge_panel import KnowledgePanel
from chatbot.tui.plan_panel import PlanPanel

App = tuple[SemplanApp, Pilot[None]]


def fill(conversation: Conversation, count: int = 60) -> None:
    for n in range(count):
        conversation.add(Speaker.ROBOT, f"report number {n}")


async def test_tab_walks_the_panels_and_the_conversation_back_to_the_input(started: App) -> None:
    app, pilot = started
    seen = [type(app.focused)]
    for _ in range(4):
        await pilot.press("tab")
        seen.append(type(app.focused))
    assert seen == [ChatInput, PlanPanel, KnowledgePanel, Conversation, ChatInput]


async def test_page_up_in_the_input_scrolls_the_conversation(started: App) -> None:
    app, pilot = started
    conversation = app.query_one(Conversation)
    fill(conversation)
    await pilot.pause()
    bottom = conversation.scroll_offset.y
    assert bottom > 0
    await pilot.press("pageup")
    await pilot.pause()
    assert conversation.scroll_offset.y < bottom
    assert isinstance(app.focused, ChatInput)


async def test_home_on_an_empty_input_goes_to_the_top_and_end_back(started: App) -> None:
    app, pilot = started
    conversation = app.query_one(Conversation)
    fill(conversation)
    await pilot.pause()
    await pilot.press("home")
    await wait_until(pilot, lambda: conversation.scroll_offset.y == 0)
    await pilot.press("end")
    await wait_until(pilot, lambda: conversation.scroll_offset.y == conversation.max_scroll_y)


async def test_home_in_a_typed_line_moves_the_cursor_not_the_conversation(started: App) -> None:
    app, pilot = started
    conversation = app.query_one(Conversation)
    fill(conversation)
    await pilot.press("g", "o", "home")
    await pilot.pause()
    assert app.query_one(ChatInput).cursor_position == 0
    assert conversation.scroll_offset.y == conversation.max_scroll_y


async def test_a_scrolled_up_conversation_stays_put_when_a_line_comes(started: App) -> None:
    app, pilot = started
    conversation = app.query_one(Conversation)
    fill(conversation)
    await pilot.pause()
    await pilot.press("pageup")
    await pilot.pause()
    where = conversation.scroll_offset.y
    conversation.add(Speaker.ROBOT, "a new line")
    await pilot.pause()
    assert conversation.scroll_offset.y == where


async def test_a_line_sent_while_scrolled_up_brings_the_end_back(started: App) -> None:
    app, pilot = started
    conversation = app.query_one(Conversation)
    fill(conversation)
    await pilot.pause()
    await pilot.press("pageup", *"hi", "enter")
    await pilot.pause()
    assert conversation.scroll_offset.y == conversation.max_scroll_y
    conversation.add(Speaker.ROBOT, "the answer")  # and what comes after it is followed
    await pilot.pause()
    assert conversation.scroll_offset.y == conversation.max_scroll_y


async def test_a_refused_line_sent_while_scrolled_up_shows_why(started: App) -> None:
    app, pilot = started
    conversation = app.query_one(Conversation)
    fill(conversation)
    await pilot.pause()
    await pilot.press("pageup", *"/find", "enter")  # /find wants words: refused, with a note
    await pilot.pause()
    assert conversation.scroll_offset.y == conversation.max_scroll_y


async def test_typing_in_a_pane_goes_to_the_input(started: App) -> None:
    app, pilot = started
    await pilot.press("tab", "h", "i")
    assert isinstance(app.focused, ChatInput)
    assert app.query_one(ChatInput).value == "hi"


async def test_a_line_typed_fast_in_a_pane_is_sent_by_its_enter(
    started: App, backend: ScriptedBackend
) -> None:
    app, pilot = started
    app.query_one(Conversation).focus()
    await pilot.pause()
    # the keys of a fast typist arrive together, before the app has a turn in between
    for key, character in [("h", "h"), ("i", "i"), ("enter", "\r")]:
        app.post_message(events.Key(key, character))
    await wait_until(pilot, lambda: backend.calls.submitted == ["hi"])


async def test_a_line_typed_before_the_screen_was_up_is_kept_and_its_newline_sends_it(
    started: App, backend: ScriptedBackend
) -> None:
    app, pilot = started
    # typed ahead, the keys reached the screen before anything had focus (as the app
    # forwards a key when nothing has focus); the line ends in a newline (ctrl+j), the
    # terminal being still in its cooked mode then
    for key, character in [*((c, c) for c in "hi"), ("ctrl+j", "\n")]:
        app.screen._forward_event(events.Key(key, character))
    await wait_until(pilot, lambda: backend.calls.submitted == ["hi"])
    assert app.query_one(ChatInput).value == ""


async def test_a_line_sent_before_the_backend_said_anything_is_told_it_is_starting() -> None:
    app = make_app(Unstarted())
    async with app.run_test() as pilot:
        await pilot.press(*"hi", "enter")
        notes = lines_from(app, Speaker.NOTE)
        assert "The robot is still starting; it will answer as soon as it can." in notes


class Unstarted(ScriptedBackend):
    """A backend that has not said anything yet, as in the first second of a start."""

    def start(self, emit: Emit) -> None:
        pass


async def test_ctrl_c_copies_the_robots_last_line(started: App) -> None:
    app, pilot = started
    conversation = app.query_one(Conversation)
    conversation.add(Speaker.ROBOT, "The coke is in the fridge.")
    conversation.add(Speaker.USER, "thanks")
    await pilot.press("ctrl+c")
    assert app.clipboard == "The coke is in the fridge."


async def test_ctrl_c_copies_the_text_selected_in_the_input(started: App) -> None:
    app, pilot = started
    await pilot.press(*"bring me", "shift+home", "ctrl+c")
    assert app.clipboard == "bring me"


async def select_with_the_mouse(pilot: Pilot[None], widget: Widget, row: int, x0: int, x1: int):
    """Drag the mouse over ``widget``'s ``row`` from column ``x0`` to ``x1`` (its region's)."""
    await pilot.mouse_down(widget, offset=(x0, row))
    await pilot.hover(widget, offset=(x1, row))
    await pilot.mouse_up(widget, offset=(x1, row))
    await pilot.pause()


async def test_ctrl_c_copies_the_words_selected_with_the_mouse_in_the_conversation(
    started: App,
) -> None:
    app, pilot = started
    conversation = app.query_one(Conversation)
    conversation.add(Speaker.ROBOT, "The coke is in the fridge.")
    conversation.add(Speaker.ROBOT, "Anything else?")
    await pilot.pause()
    row = next(
        y for y in range(conversation.size.height) if "fridge" in conversation.render_line(y).text
    )
    start = conversation.render_line(row).text.index("coke") + 1  # the padding's column
    # from the c to the s, both taken
    await select_with_the_mouse(pilot, conversation, row, start, start + len("coke is") - 1)
    await pilot.press("ctrl+c")
    assert app.clipboard == "coke is"


async def test_the_words_selected_are_drawn_selected_and_still_readable(started: App) -> None:
    app, pilot = started
    conversation = app.query_one(Conversation)
    conversation.add(Speaker.ROBOT, "The coke is in the fridge.")
    await pilot.pause()
    row = next(
        y for y in range(conversation.size.height) if "fridge" in conversation.render_line(y).text
    )
    start = conversation.render_line(row).text.index("coke")
    await select_with_the_mouse(pilot, conversation, row, start + 1, start + 4)
    segments = [s for s in conversation.render_line(row) if s.text.strip()]
    chosen = next(s for s in segments if s.text == "coke").style
    plain = next(s for s in segments if "fridge" in s.text).style
    assert chosen is not None and plain is not None
    assert chosen.bgcolor != plain.bgcolor and chosen.color == plain.color


async def test_ctrl_c_after_a_click_copies_the_robots_last_line(started: App) -> None:
    app, pilot = started
    conversation = app.query_one(Conversation)
    conversation.add(Speaker.ROBOT, "The coke is in the fridge.")
    await pilot.pause()
    await select_with_the_mouse(pilot, conversation, 0, 3, 3)
    await pilot.press("ctrl+c")
    assert app.clipboard == "The coke is in the fridge."


async def test_the_plan_panel_can_be_selected_and_copied(started: App) -> None:
    app, pilot = started
    app.apply_event(PlanShown((StepView(0, "go to the fridge", StepState.PENDING),)))
    await pilot.pause()
    plan = app.query_one(PlanPanel)
    await select_with_the_mouse(pilot, plan, 1, 2, 1 + len("· 1. go"))  # border, padding
    await pilot.press("ctrl+c")
    assert app.clipboard == "· 1. go"


async def test_the_same_line_again_is_counted_not_repeated(started: App) -> None:
    app, pilot = started
    conversation = app.query_one(Conversation)
    before = len(conversation.entries())
    for _ in range(3):
        conversation.add(Speaker.ROBOT, "So I made a new plan.")
    await pilot.pause()
    assert len(conversation.entries()) == before + 1
    assert conversation.counted_entries()[-1].count == 3
    last_text = [conversation.render_line(y).text for y in range(conversation.size.height)]
    assert any("So I made a new plan. (×3)" in line for line in last_text)


async def test_the_whole_conversation_is_kept(started: App) -> None:
    app, _ = started
    conversation = app.query_one(Conversation)
    fill(conversation, 1000)
    assert conversation.entries()[1] == (Speaker.ROBOT, "report number 0")
    assert conversation.find("number 999") == [len(conversation.entries()) - 1]


async def test_a_new_theme_restyles_the_lines_already_written(started: App) -> None:
    app, pilot = started
    conversation = app.query_one(Conversation)
    conversation.add(Speaker.ROBOT, "an old line")
    await pilot.pause()
    app.theme = "textual-dark"
    await pilot.pause()
    dark = list(conversation.render_line(0))[0].style
    app.theme = "textual-light"
    await pilot.pause()
    light = list(conversation.render_line(0))[0].style
    assert dark is not None and light is not None and dark.bgcolor != light.bgcolor
    # (the style carries the text's offsets too, for the mouse's selection)
    assert light.clear_meta_and_links() == conversation.rich_style + (
        conversation.get_component_rich_style("conversation--note")
    )


async def test_find_scrolls_back_to_the_newest_line_with_the_words(started: App) -> None:
    app, pilot = started
    conversation = app.query_one(Conversation)
    conversation.add(Speaker.ROBOT, "The coke is in the fridge.")
    fill(conversation)
    await pilot.pause()
    await pilot.press(*"/find fridge", "enter")
    await pilot.pause()
    first_line = conversation.render_line(0).text
    assert "fridge" in first_line


async def test_find_with_no_match_says_so(started: App) -> None:
    app, pilot = started
    await pilot.press(*"/find zebra", "enter")
    await pilot.pause()
    assert "Nothing said so far has 'zebra' in it." in lines_from(app, Speaker.NOTE)


async def test_up_pressed_before_the_screen_was_up_brings_back_the_last_line(
    started: App,
) -> None:
    app, pilot = started
    app.history.add("bring me a coke")
    # typed ahead, the key reached the screen while nothing had focus: it comes to the
    # app, past the input's bindings, once the input has focus
    await app.on_key(events.Key("up", None))
    await wait_until(pilot, lambda: app.query_one(ChatInput).value == "bring me a coke")
