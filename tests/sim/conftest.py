"""A Sim factory for the skill tests: DIRECT mode, closed after each test."""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence

import pytest
from sim_worlds import MakeSim

from kb.worldspec import WorldSpec
from sim.engine import Sim
from sim.script import load_script
from sim.skills import SKILLS


@pytest.fixture
def make_sim() -> Iterator[MakeSim]:
    made: list[Sim] = []

    def make(w: WorldSpec, events: Sequence[Mapping[str, object]] = (), **kwargs: object) -> Sim:
        sim = Sim(w, load_script(events, w), skills=SKILLS, **kwargs)  # type: ignore[arg-type]
        made.append(sim)
        return sim

    yield make
    for sim in made:
        sim.close()
