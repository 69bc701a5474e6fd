"""The plan does not depend on how loaded the machine is (issues 13 and 14).

The solver's choice among equally short plans follows the order the horizons were
grounded in; once the chunks of horizons were cut to the seconds left, and the same
request got its deliveries in another order on a loaded machine. Here the machine is a
clock that says every horizon grounded took long.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import clingo
from asp_worlds import coke_on, two_rooms

from asp.planner import Planner
from asp.request import plan_frames
from asp.result import PlanResult, PlanStatus
from kb.frames import Action, Frame
from kb.snapshot import KnowledgeSnapshot


class SlowMachine:
    """A clock, and controls on which each program part grounded costs ``per_part`` s."""

    def __init__(self, per_part: float) -> None:
        self.per_part = per_part
        self.now = 0.0

    def __call__(self) -> float:
        return self.now

    def control(self, arguments: Sequence[str]) -> clingo.Control:
        machine = self

        class Slow(clingo.Control):
            def ground(
                self,
                parts: Sequence[tuple[str, Sequence[clingo.Symbol]]] = (("base", ()),),
                context: object = None,
            ) -> None:
                machine.now += machine.per_part * len(parts)
                super().ground(parts, context)

        return Slow(list(arguments), logger=lambda _code, _message: None)


def coke_and_fridge_apple() -> KnowledgeSnapshot:
    """The coke seen on the kitchen table; an apple the person says is in the fridge."""
    entities, facts = coke_on("kitchen_table", "kitchen")
    return two_rooms(entities, facts)


BOTH = [Frame(Action.BRING, object="coke"), Frame(Action.BRING, object="apple", source="fridge")]


def steps(result: PlanResult) -> list[str]:
    return [f"{s.action}({','.join(s.args)})" for s in result.steps]


def slow_plan(per_part: float, limit_s: float) -> PlanResult:
    machine = SlowMachine(per_part)
    planner = Planner(time_limit_s=limit_s, clock=machine, control_factory=machine.control)
    return plan_frames(BOTH, coke_and_fridge_apple(), planner)


def test_a_slow_machine_gets_the_plan_a_fast_one_gets() -> None:
    fast = plan_frames(BOTH, coke_and_fridge_apple(), Planner())
    # Each part grounded takes 0.3 s: the plan takes 8.7 of the 10 s. The chunks cut to
    # the seconds left (as they once were) grounded the horizons in other calls, and
    # the apple came first.
    slow = slow_plan(per_part=0.3, limit_s=10.0)
    assert fast.solved and slow.solved
    assert steps(slow) == steps(fast)


def test_a_machine_too_slow_for_the_limit_gets_no_plan_rather_than_another() -> None:
    slow = slow_plan(per_part=1.0, limit_s=10.0)
    assert slow.status is PlanStatus.TIMEOUT
    assert slow.steps == ()


def test_a_search_that_ended_counts_though_the_clock_passed_the_deadline_meanwhile() -> None:
    machine = SlowMachine(per_part=0.0)

    class LateSolve(clingo.Control):
        """Every solve ends on its own, but past the deadline."""

        def solve(self, *args: Any, **kwargs: Any) -> Any:
            result = super().solve(*args, **kwargs)
            machine.now += 100.0
            return result

    planner = Planner(
        time_limit_s=50.0,
        clock=machine,
        control_factory=lambda a: LateSolve(list(a), logger=lambda _c, _m: None),
    )
    snapshot = two_rooms(*coke_on("kitchen_table", "kitchen"))
    assert plan_frames([Frame(Action.BRING, object="coke")], snapshot, planner).solved
