"""Pilot tests: the /commands typed in the chat."""

from __future__ import annotations

from pathlib import Path

import yaml
from textual.pilot import Pilot
from tui_helpers import SIZE, lines_from, wait_until
from tui_scripted_backend import BELIEFS, ScriptedBackend

from chatbot.app import SemplanApp, make_app
from chatbot.session import StepState
from chatbot.tui.choices import ChoiceBar
from chatbot.tui.conversation import Speaker
from chatbot.tui.knowledge_panel import KnowledgePanel
from chatbot.tui.plan_panel import PlanPanel

App = tuple[SemplanApp, Pilot[None]]


async def type_line(pilot: Pilot[None], text: str) -> None:
    await pilot.press(*text)
    await pilot.press("enter")


async def test_slash_save_hands_the_path_to_the_backend(
    started: App, backend: ScriptedBackend, tmp_path: Path
) -> None:
    _, pilot = started
    target = tmp_path / "session.yaml"
    await type_line(pilot, f"/save {target}")
    await wait_until(pilot, target.exists)
    assert backend.calls.saved == [target]


async def test_a_saved_transcript_replays_to_the_same_robot_lines(
    started: App, tmp_path: Path
) -> None:
    app, pilot = started
    await type_line(pilot, "bring me a cup")
    await wait_until(pilot, lambda: bool(app.query_one(ChoiceBar).choices))
    await type_line(pilot, "2")
    await wait_until(pilot, lambda: "Done." in lines_from(app, Speaker.ROBOT))
    target = tmp_path / "session.yaml"
    await type_line(pilot, f"/save {target}")
    await wait_until(pilot, target.exists)

    turns = yaml.safe_load(target.read_text())["turns"]
    expected = [turn["robot"] for turn in turns if "robot" in turn]
    replay_backend = ScriptedBackend()
    replay = make_app(replay_backend)
    async with replay.run_test(size=SIZE) as replay_pilot:
        await wait_until(replay_pilot, replay_backend.started.is_set)
        for turn in turns:
            if "user" in turn:
                await type_line(replay_pilot, turn["user"])
        await wait_until(
            replay_pilot, lambda: len(lines_from(replay, Speaker.ROBOT)) >= len(expected)
        )
    assert [t["robot"] for t in replay_backend.transcript if "robot" in t] == expected
    assert len(expected) == 2


async def test_slash_why_asks_the_backend(started: App, backend: ScriptedBackend) -> None:
    app, pilot = started
    await type_line(pilot, "/why")
    await wait_until(pilot, lambda: "I am doing what you asked." in lines_from(app, Speaker.ROBOT))
    assert backend.calls.explains == 1


async def test_slash_reset_clears_the_plan_and_resets_the_backend(
    started: App, backend: ScriptedBackend
) -> None:
    app, pilot = started
    await type_line(pilot, "go to the kitchen")
    plan = app.query_one(PlanPanel)
    await wait_until(pilot, lambda: [s.status for s in plan.steps] == [StepState.DONE])
    await type_line(pilot, "/reset")
    await wait_until(pilot, lambda: backend.calls.resets == 1)
    assert plan.steps == ()


async def test_slash_world_with_a_missing_file_says_so_and_loads_nothing(
    started: App, backend: ScriptedBackend, tmp_path: Path
) -> None:
    app, pilot = started
    await type_line(pilot, f"/world {tmp_path / 'nowhere.yaml'}")
    await pilot.pause()
    assert any("There is no world file" in line for line in lines_from(app, Speaker.NOTE))
    assert backend.calls.worlds == []


async def test_slash_world_hands_an_existing_file_to_the_backend(
    started: App, backend: ScriptedBackend, tmp_path: Path
) -> None:
    _, pilot = started
    world = tmp_path / "flat.yaml"
    world.write_text("name: flat\n")
    await type_line(pilot, f"/world {world}")
    await wait_until(pilot, lambda: backend.calls.worlds == [world.resolve()])


async def test_slash_kb_lists_beliefs_and_shows_the_panel(started: App) -> None:
    app, pilot = started
    await pilot.press("f3")
    assert not app.query_one(KnowledgePanel).display
    await type_line(pilot, "/kb")
    assert app.query_one(KnowledgePanel).display
    assert f"I believe: {'; '.join(BELIEFS)}." in lines_from(app, Speaker.ROBOT)


async def test_slash_help_lists_every_command(started: App) -> None:
    app, pilot = started
    await type_line(pilot, "/help")
    help_text = lines_from(app, Speaker.NOTE)[-1]
    for command in ("/help", "/stop", "/why", "/kb", "/save FILE", "/reset", "/world FILE"):
        assert command in help_text


async def test_an_unknown_command_gets_a_suggestion(started: App, backend: ScriptedBackend) -> None:
    app, pilot = started
    await type_line(pilot, "/stpo")
    await pilot.pause()
    assert "Did you mean /stop?" in lines_from(app, Speaker.NOTE)[-1]
    assert backend.calls.stops == 0


async def test_slash_quit_shuts_the_backend_down_and_exits(
    started: App, backend: ScriptedBackend
) -> None:
    app, pilot = started
    await type_line(pilot, "/quit")
    await wait_until(pilot, lambda: app.return_code is not None)
    assert len(backend.calls.shutdowns) == 1
