"""The simulator refuses a world for planning alone, and says why."""

from __future__ import annotations

import pytest

from kb.world import parse_world
from sim.layout import SimError
from sim.robot import SimRobot

FLAT = """\
name: flat
speaker: ann
house:
  rooms: [{id: hall}]
  furniture: [{id: shelf, type: shelf, room: hall}]
knowledge:
  robot: {room: hall, near: shelf}
  people: [{id: ann, name: Ann, gender: female, near: shelf}]
"""


def test_a_world_for_planning_alone_cannot_be_simulated() -> None:
    with pytest.raises(SimError, match="planning alone"):
        SimRobot(parse_world(FLAT, source="flat.yaml"))
