"""The chat's views hand what the robot knows to a knowledge listener after plans and steps."""

from __future__ import annotations

from asp.run import events as ev
from chatbot.event_views import EventViews
from kb.snapshot import KnowledgeSnapshot
from kb.store import KnowledgeBase
from kb.world import parse_world

WORLD = """\
name: wiring_house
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
  objects:
    - {id: coke1, type: coke, on: cupboard}
knowledge:
  robot: {room: kitchen, near: cupboard}
  people:
    - {id: jamie, name: Jamie, gender: male}
"""
STEP = ev.StepRef(0, "findObj", ("coke1", "cupboard"))


def views_with_listener() -> tuple[EventViews, list[KnowledgeSnapshot]]:
    kb = KnowledgeBase.from_world(parse_world(WORLD))
    told: list[KnowledgeSnapshot] = []
    views = EventViews(kb, lambda event: None, told.append)
    views.show(ev.Planned((STEP,)))
    return views, told


def test_a_new_plan_tells_the_knowledge_listener() -> None:
    _, told = views_with_listener()
    assert len(told) == 1


def test_a_finished_step_tells_the_knowledge_listener() -> None:
    views, told = views_with_listener()
    views.show(ev.StepDone(STEP))
    assert len(told) == 2


def test_a_failed_step_tells_the_knowledge_listener() -> None:
    views, told = views_with_listener()
    views.show(ev.StepFailed(STEP, "failed", "no coke there"))
    assert len(told) == 2


def test_showing_the_knowledge_tells_the_listener_the_same_snapshot() -> None:
    views, told = views_with_listener()
    views.show_knowledge()
    assert told[-1].speaker == "jamie" and "cupboard" in told[-1].entities


def test_views_without_a_listener_still_show_the_knowledge() -> None:
    shown: list[object] = []
    kb = KnowledgeBase.from_world(parse_world(WORLD))
    EventViews(kb, shown.append).show_knowledge()
    assert len(shown) == 1
