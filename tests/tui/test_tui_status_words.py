"""The status line's place in the robot's words, from what the KB believes of the robot."""

from __future__ import annotations

from chatbot.event_views import EventViews
from chatbot.session import RobotStatus, SessionEvent
from kb.store import KnowledgeBase
from kb.world import parse_world

WORLD = """\
name: status_house
speaker: jamie
house:
  rooms:
    - {id: kitchen, x: [0, 4], y: [0, 4]}
  furniture:
    - {id: cupboard, type: cupboard, room: kitchen, at: [1, 0.5], size: [0.8, 0.6, 1.0]}
truth:
  robot: {room: kitchen, near: cupboard}
  people:
    - {id: jamie, name: Jamie, gender: male, room: kitchen, near: cupboard}
knowledge:
  robot: ROBOT
  people:
    - {id: jamie, name: Jamie, gender: male}
"""


def place_shown(robot: str) -> str:
    kb = KnowledgeBase.from_world(parse_world(WORLD.replace("ROBOT", robot)))
    shown: list[SessionEvent] = []
    EventViews(kb, shown.append).show_status()
    (status,) = shown
    assert isinstance(status, RobotStatus)
    return status.place


def test_a_robot_near_furniture_is_near_it_in_its_room() -> None:
    assert place_shown("{room: kitchen, near: cupboard}") == "near the cupboard (the kitchen)"


def test_a_robot_in_a_room_near_nothing_is_in_the_room() -> None:
    # just through a door: no "(the kitchen)" hanging after an empty place
    assert place_shown("{room: kitchen}") == "in the kitchen"
