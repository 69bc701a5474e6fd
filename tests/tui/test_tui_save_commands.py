"""/save asks before it replaces a file; `semplan` alone prints its help and exits 2."""

from __future__ import annotations

from pathlib import Path

import pytest
from textual.pilot import Pilot
from tui_helpers import lines_from, wait_until
from tui_scripted_backend import ScriptedBackend

from chatbot.app import SemplanApp
from chatbot.cli import main
from chatbot.tui.conversation import Speaker

App = tuple[SemplanApp, Pilot[None]]


async def type_line(pilot: Pilot[None], text: str) -> None:
    await pilot.press(*text)
    await pilot.press("enter")


async def test_save_onto_an_existing_file_asks_first(
    started: App, backend: ScriptedBackend, tmp_path: Path
) -> None:
    app, pilot = started
    target = tmp_path / "mine.yaml"
    target.write_text("mine\n")
    await type_line(pilot, f"/save {target}")
    await pilot.pause(0.1)
    assert backend.calls.saved == []
    assert target.read_text() == "mine\n"
    assert any("already exists" in line for line in lines_from(app, Speaker.NOTE))


async def test_save_again_onto_the_same_file_replaces_it(
    started: App, backend: ScriptedBackend, tmp_path: Path
) -> None:
    _, pilot = started
    target = tmp_path / "mine.yaml"
    target.write_text("mine\n")
    await type_line(pilot, f"/save {target}")
    await type_line(pilot, f"/save {target}")
    await wait_until(pilot, lambda: target.read_text() != "mine\n")
    assert backend.calls.saved == [target]


async def test_asking_about_one_file_does_not_replace_another(
    started: App, backend: ScriptedBackend, tmp_path: Path
) -> None:
    _, pilot = started
    first, second = tmp_path / "a.yaml", tmp_path / "b.yaml"
    first.write_text("a\n")
    second.write_text("b\n")
    await type_line(pilot, f"/save {first}")
    await type_line(pilot, f"/save {second}")
    await pilot.pause(0.1)
    assert backend.calls.saved == []


def test_semplan_alone_prints_the_help_and_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert main([]) == 2
    assert "usage: semplan" in capsys.readouterr().err
