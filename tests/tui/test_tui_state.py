"""What the chat keeps between runs under its state folder: the input history, the theme."""

from __future__ import annotations

from pathlib import Path

from tui_helpers import SIZE, wait_until
from tui_scripted_backend import ScriptedBackend

from chatbot.app import make_app
from chatbot.tui.chat_input import ChatInput
from chatbot.tui.history import InputHistory


def test_lines_entered_are_read_back_by_the_next_history(tmp_path: Path) -> None:
    path = tmp_path / "history"
    first = InputHistory(path=path)
    first.add("bring me a coke")
    first.add("/why")
    assert InputHistory(path=path).lines == ("bring me a coke", "/why")


def test_the_file_keeps_only_about_the_newest_lines(tmp_path: Path) -> None:
    path = tmp_path / "history"
    history = InputHistory(limit=3, path=path)
    for n in range(20):
        history.add(f"line {n}")
    assert InputHistory(limit=3, path=path).lines == ("line 17", "line 18", "line 19")
    assert len(path.read_text().splitlines()) <= 6


def test_an_unreadable_history_file_means_an_empty_history(tmp_path: Path) -> None:
    folder = tmp_path / "history"
    folder.mkdir()  # a folder where the file should be: neither readable nor writable
    history = InputHistory(path=folder)
    history.add("go to the kitchen")
    assert history.lines == ("go to the kitchen",)


async def test_the_next_run_walks_back_to_what_was_typed_before(tmp_path: Path) -> None:
    for run, line in enumerate(("go to the kitchen", "")):
        backend = ScriptedBackend()
        app = make_app(backend, state_dir=tmp_path)
        async with app.run_test(size=SIZE) as pilot:
            await wait_until(pilot, backend.started.is_set)
            if run == 0:
                await pilot.press(*line, "enter")
                await pilot.pause()
            else:
                await pilot.press("up")
                assert app.query_one(ChatInput).value == "go to the kitchen"


async def test_the_chosen_theme_is_the_next_runs_theme(tmp_path: Path) -> None:
    for run in range(2):
        backend = ScriptedBackend()
        app = make_app(backend, state_dir=tmp_path)
        async with app.run_test(size=SIZE) as pilot:
            await wait_until(pilot, backend.started.is_set)
            if run == 0:
                assert app.theme != "nord"
                app.theme = "nord"
                await pilot.pause()
            else:
                assert app.theme == "nord"
