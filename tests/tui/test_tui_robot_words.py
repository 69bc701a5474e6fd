"""Every robot line of a real chat session is plain English: no internal ids (issue 14).

One chat on the real stack (shipped models, dialogue, clingo, executive, pybullet) in
the small flat goes through what a person does in a first session: a search that runs
out, a "why?", a task stopped half-way and carried on, a question about where a thing
is, and a request for the thing someone holds. Every robot line on the screen is then
scanned with the same patterns as the transcript replays' lines.
"""

from __future__ import annotations

import importlib.util
import time
from collections.abc import Callable
from pathlib import Path
from types import ModuleType

from textual.pilot import Pilot
from tui_helpers import lines_from

from chatbot.app import SemplanApp, make_app
from chatbot.backend import SimBackend
from chatbot.session import RerunMode, RerunTarget
from chatbot.tui.conversation import Speaker

TESTS = Path(__file__).resolve().parents[1]
FLAT = TESTS.parent / "transcripts" / "faults" / "worlds" / "flat.yaml"
REAL_WAIT_S = 60.0


def _robot_words() -> ModuleType:
    """The replays' scanner, shared so both kinds of test hold robot lines to one rule."""
    spec = importlib.util.spec_from_file_location(
        "robot_words", TESTS / "replay" / "robot_words.py"
    )
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


async def wait_long(
    pilot: Pilot[None], condition: Callable[[], bool], said: Callable[[], list[str]] = list
) -> None:
    deadline = time.monotonic() + REAL_WAIT_S
    while not condition():
        assert time.monotonic() < deadline, f"the robot did not get there in time: {said()}"
        await pilot.pause(0.1)


async def say(pilot: Pilot[None], text: str) -> None:
    for key in text:
        await pilot.press("space" if key == " " else key)
    await pilot.press("enter")


def robot(app: SemplanApp) -> list[str]:
    return lines_from(app, Speaker.ROBOT)


async def say_and_wait(
    pilot: Pilot[None], app: SemplanApp, text: str, until: Callable[[str], bool]
) -> None:
    """Say ``text``, then wait for a robot line after it that meets ``until``."""
    before = len(robot(app))
    await say(pilot, text)
    await wait_long(pilot, lambda: any(until(t) for t in robot(app)[before:]), lambda: robot(app))


async def test_no_robot_line_of_a_chat_session_shows_an_internal_name(tmp_path: Path) -> None:
    backend = SimBackend(
        world_path=FLAT, kb_path=tmp_path / "kb.sqlite", rerun=RerunTarget(RerunMode.OFF)
    )
    app = make_app(backend)
    async with app.run_test(size=(120, 40)) as pilot:
        await wait_long(pilot, lambda: any("ready" in t for t in robot(app)))
        # a search that runs out: the report names every place looked at
        await say_and_wait(pilot, app, "bring me a banana", lambda t: "I searched" in t)
        await say_and_wait(pilot, app, "why?", lambda t: "not doing anything" in t)
        # questions about a thing Mary holds
        await say_and_wait(pilot, app, "bring Mary the coke", lambda t: t.startswith("Done"))
        await say_and_wait(pilot, app, "where is the coke?", lambda t: "Mary has" in t)
        # a task stopped, then carried on to its end, whichever it is: a stop that comes
        # while the robot grasps can drop the thing it grasped (the physics), so the
        # task carried on may end either way; what it says is what is checked here
        # (said where: the coke known is Mary's, so "a coke" alone is answered, not run)
        await say_and_wait(
            pilot, app, "bring me a coke from the kitchen", lambda t: t.startswith("OK")
        )
        await say_and_wait(pilot, app, "stop", lambda t: t.startswith("I stopped"))
        await say_and_wait(pilot, app, "carry on", lambda t: "hand" in t or t.startswith("Done"))
        lines = robot(app)
    assert len(lines) >= 8, lines
    assert not _robot_words().internal_names(lines), "\n".join(lines)
