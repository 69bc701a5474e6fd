"""A kept KB meets a freshly started robot: its pose and hands are sensed anew."""

from __future__ import annotations

from kb_worlds import TINY

from kb.facts import Fact, Pred
from kb.resume import ContinuedClock, wake_up
from kb.robot import Observation, SkillOutcome, SkillStatus, Step
from kb.store import KnowledgeBase
from kb.world import parse_world


def f(pred: str, *args: str) -> Fact:
    return Fact(Pred(pred), args)


def left_in_the_den_holding_the_coke() -> tuple[KnowledgeBase, object]:
    world = parse_world(TINY, source="tiny.yaml")
    kb = KnowledgeBase.from_world(world)
    kb.believe(f("inRoom", "robot", "den"), 5.0)
    kb.believe(f("isNear", "robot", "shelf"), 5.0)
    kb.believe(f("isHeld", "coke1", "robot"), 6.0)
    kb.believe(f("inHand", "coke1", "hand"), 6.0)
    return kb, world


def test_waking_up_puts_the_robot_back_at_the_worlds_start() -> None:
    kb, world = left_in_the_den_holding_the_coke()
    wake_up(kb, world.truth.robot)  # type: ignore[attr-defined]
    assert kb.holds(f("inRoom", "robot", "hall")) and kb.holds(f("isNear", "robot", "table"))
    assert not kb.holds(f("isNear", "robot", "shelf"))


def test_waking_up_empties_the_hand_and_leaves_the_held_thing_with_no_place() -> None:
    kb, world = left_in_the_den_holding_the_coke()
    replaced = wake_up(kb, world.truth.robot)  # type: ignore[attr-defined]
    assert kb.holds(f("empty", "hand"))
    assert f("inHand", "coke1", "hand") in replaced and f("isHeld", "coke1", "robot") in replaced
    assert not any(b.fact.args[0] == "coke1" and b.fact.pred is Pred.IS_HELD for b in kb.beliefs())


def test_waking_up_where_the_kb_already_has_the_robot_changes_nothing() -> None:
    world = parse_world(TINY, source="tiny.yaml")
    kb = KnowledgeBase.from_world(world)
    assert wake_up(kb, world.truth.robot) == ()


class _OneLook:
    def __init__(self) -> None:
        self.look = Observation(time=1.5, robot_room="hall", robot_near="table")

    def execute(self, step: Step, timeout_s: float) -> SkillOutcome:
        return SkillOutcome(step, SkillStatus.SUCCEEDED, observations=(self.look,))

    def observe(self) -> tuple[Observation, ...]:
        return (self.look,)

    def stop(self) -> None: ...

    def close(self) -> None: ...


def test_a_continued_clock_moves_every_observation_past_the_kbs_time() -> None:
    robot = ContinuedClock(_OneLook(), 100.0)
    outcome = robot.execute(Step("moveTo", ("table", "hall")), 5.0)
    assert [o.time for o in outcome.observations] == [101.5]
    assert [o.time for o in robot.observe()] == [101.5]
