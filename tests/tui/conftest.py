"""Fixtures for the Pilot tests: a scripted backend and a started app."""

from __future__ import annotations

from collections.abc import AsyncIterator

import pytest
from textual.pilot import Pilot
from tui_helpers import SIZE, wait_until
from tui_scripted_backend import ScriptedBackend

from chatbot.app import SemplanApp, make_app


@pytest.fixture
def backend() -> ScriptedBackend:
    return ScriptedBackend()


@pytest.fixture
async def started(backend: ScriptedBackend) -> AsyncIterator[tuple[SemplanApp, Pilot[None]]]:
    """A running app at SIZE whose scripted backend has loaded."""
    app = make_app(backend)
    async with app.run_test(size=SIZE) as pilot:
        await wait_until(pilot, backend.started.is_set)
        await pilot.pause()
        yield app, pilot
