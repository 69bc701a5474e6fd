"""A kept KB meets a freshly started robot: the robot's own state is sensed, not remembered.

`semplan run` builds the simulated house from the world file every time: the robot
wakes where the world puts it, with empty grippers, whatever the KB remembers of where
the last run (or one killed half-way) left it. A real robot does the same when it is
switched on: it localises and feels its gripper before it trusts any plan. So a run
starts by believing the robot's start pose and hands (``wake_up``), which replaces
what the KB held about them; what it believed about everything else stays, to be
checked by looking as usual. The simulator's clock starts at 0 each time, so its
times are moved on past the KB's (``ContinuedClock``): the history stays in order.
"""

from __future__ import annotations

from dataclasses import replace

from kb.facts import Fact, Pred
from kb.robot import Observation, Robot, SkillOutcome, Step
from kb.store import KnowledgeBase
from kb.worldspec import RobotSpec


def wake_up(kb: KnowledgeBase, start: RobotSpec) -> tuple[Fact, ...]:
    """Believe the robot is at ``start`` with every gripper empty; return what that replaced.

    One transaction: a kill leaves either the old knowledge or the new, never a mix.
    Things the robot believed it held have no known place afterwards (in the fresh
    house they are wherever the world file puts them): the planner looks for them.
    """
    robot = start.id
    with kb.transaction():
        now = kb.now
        before = {b.fact for b in kb.beliefs()}
        near = start.near if start.near is not None and kb.entity(start.near) else None
        for fact in sorted(before):
            held = fact.pred is Pred.IS_HELD and fact.args[1] == robot
            elsewhere = fact.pred is Pred.IS_NEAR and fact.args[0] == robot
            if held or (elsewhere and fact.args[1] != near):
                kb.retract(fact, now)
        kb.believe(Fact(Pred.IN_ROOM, (robot, start.room)), now)
        if near is not None:
            kb.believe(Fact(Pred.IS_NEAR, (robot, near)), now)
        for gripper in kb.grippers:
            # an empty gripper replaces inHand(O, G) (kb/upkeep.py)
            kb.believe(Fact(Pred.EMPTY, (gripper,)), now)
        after = {b.fact for b in kb.beliefs()}
    return tuple(sorted(before - after))


class ContinuedClock:
    """A robot whose observation times go on from ``offset`` (the KB's clock at the start).

    Only times change: what the robot saw, and how its steps went, pass through as is.
    """

    def __init__(self, robot: Robot, offset: float) -> None:
        self.robot = robot
        self.offset = offset

    def execute(self, step: Step, timeout_s: float) -> SkillOutcome:
        outcome = self.robot.execute(step, timeout_s)
        return replace(outcome, observations=self._later(outcome.observations))

    def observe(self) -> tuple[Observation, ...]:
        return self._later(self.robot.observe())

    def stop(self) -> None:
        self.robot.stop()

    def close(self) -> None:
        self.robot.close()

    def _later(self, observations: tuple[Observation, ...]) -> tuple[Observation, ...]:
        if not self.offset:
            return observations
        return tuple(replace(o, time=round(o.time + self.offset, 4)) for o in observations)
