"""The executive passes a place said between two tasks, in the order said."""

from __future__ import annotations

from exec_fake_robot import FakeRobot
from exec_worlds import kb_of, world

from asp.planner import Planner
from asp.run import events as ev
from asp.run.executive import Executive
from kb.frames import SPEAKER, Action, Frame

THINGS = (
    "    - {id: cup1, type: cup, on: kitchen_table}\n"
    "    - {id: book1, type: book, on: cupboard}"
)

THERE_BETWEEN = [
    Frame(Action.BRING, object="cup1", goal=SPEAKER),
    Frame(Action.MOVE, goal="dining_room", then=True),
    Frame(Action.BRING, object="book1", goal=SPEAKER, then=True),
]
"""Bring me the cup, then go to the dining room, then bring me the book."""


def test_the_robot_goes_there_between_the_two_deliveries() -> None:
    spec = world(truth=THINGS, known=THINGS)
    events: list[ev.ExecutiveEvent] = []
    robot = FakeRobot(spec)
    Executive(kb_of(spec), robot, Planner(time_limit_s=20.0), [events.append]).run(THERE_BETWEEN)
    done = [(s.action, s.args[0]) for s in robot.executed]
    there = done.index(("moveIn", "dining_room"))
    assert done.index(("give", "cup1")) < there < done.index(("give", "book1"))
    assert any(isinstance(e, ev.GoalReached) for e in events)
