"""The chat on the real stack: shipped models, dialogue, clingo, executive, pybullet."""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

from textual.pilot import Pilot
from tui_helpers import lines_from

from chatbot.app import make_app
from chatbot.backend import SimBackend
from chatbot.session import RerunMode, RerunTarget, StepState
from chatbot.tui.conversation import Speaker
from chatbot.tui.plan_panel import PlanPanel

REAL_WAIT_S = 120.0


async def wait_long(pilot: Pilot[None], condition: Callable[[], bool]) -> None:
    deadline = time.monotonic() + REAL_WAIT_S
    while not condition():
        assert time.monotonic() < deadline, "the real robot did not get there in time"
        await pilot.pause(0.1)


async def test_a_hint_given_in_the_chat_after_the_plan_runs_it_on_the_robot_to_done(
    tmp_path: Path,
) -> None:
    backend = SimBackend(
        world_path=None, kb_path=tmp_path / "kb.sqlite", rerun=RerunTarget(RerunMode.OFF)
    )
    app = make_app(backend)
    async with app.run_test(size=(120, 40)) as pilot:
        await wait_long(pilot, lambda: any("ready" in t for t in lines_from(app, Speaker.ROBOT)))
        for key in "bring me a coke":
            await pilot.press("space" if key == " " else key)
        await pilot.press("enter")
        # no question: it says where it looks first, and takes the hint that follows
        await wait_long(
            pilot, lambda: any("I don't know where" in t for t in lines_from(app, Speaker.ROBOT))
        )
        for key in "in the kitchen":
            await pilot.press("space" if key == " " else key)
        await pilot.press("enter")
        panel = app.query_one(PlanPanel)
        await wait_long(
            pilot, lambda: any(t.startswith("Done") for t in lines_from(app, Speaker.ROBOT))
        )
        # Every step settled and the last one done. A look may have failed before the
        # hint came (the robot moves while the hint is typed): that row stays, as shown.
        unsettled = (StepState.PENDING, StepState.RUNNING)
        assert panel.steps and not [s for s in panel.steps if s.status in unsettled]
        assert panel.steps[-1].status is StepState.DONE
