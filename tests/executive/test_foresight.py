"""A search's next plan is made while the robot looks, and used only if it fits (issue 14)."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from exec_fake_robot import FakeRobot
from exec_worlds import kb_of, world

from asp.goals import Goal, make_goal
from asp.initial_state import build_problem
from asp.planner import Planner
from asp.run import events as ev
from asp.run.bookkeeping import Adopted, adopt, give_up_place
from asp.run.executive import Executive
from asp.run.foresight import Foresight, after_the_search
from kb.facts import Fact, Pred
from kb.frames import Action, Frame
from kb.store import KnowledgeBase

BRING_COKE_FROM_KITCHEN = [Frame(Action.BRING, object="coke", source="kitchen", goal="speaker")]


@pytest.fixture(scope="module")
def planner() -> Iterator[Planner]:
    yield Planner(time_limit_s=20.0)


def searching(planner: Planner) -> tuple[KnowledgeBase, Goal, Adopted]:
    """A KB whose adopted plan looks for an assumed coke on the kitchen table."""
    kb = kb_of(world())
    goal = make_goal(BRING_COKE_FROM_KITCHEN, kb.snapshot())
    problem = build_problem(goal, kb.snapshot())
    adopted = adopt(kb, problem, planner.plan(problem))
    return kb, goal, adopted


def test_the_kb_after_a_miss_is_the_one_the_executive_records(planner: Planner) -> None:
    kb, _, adopted = searching(planner)
    steps = list(adopted.steps)
    start = next(i for i, s in enumerate(steps) if s.action == "moveTo")
    predicted = after_the_search(steps[start:], adopted.snapshot)
    look = steps[start + 1]
    give_up_place(kb, look.args[0], look.args[1])
    real = kb.snapshot()
    assert predicted is not None
    assert predicted.searched == real.searched
    assert predicted.entities == real.entities
    assert predicted.assumed_facts() == real.assumed_facts()


def test_a_step_that_begins_no_search_plans_nothing_ahead(planner: Planner) -> None:
    _, _, adopted = searching(planner)
    later = [s for s in adopted.steps if s.action in ("pickup", "give")]
    assert later and all(after_the_search([s], adopted.snapshot) is None for s in later)


def test_entering_the_room_foresees_every_place_in_it_seen(planner: Planner) -> None:
    _, _, adopted = searching(planner)
    steps = list(adopted.steps)
    assert steps[0].action == "moveIn" and steps[0].args[0] == "kitchen"
    predicted = after_the_search(steps, adopted.snapshot)
    assert predicted is not None
    assert {"kitchen_table", "cupboard"} <= predicted.searched
    assert not [f for f in predicted.assumed_facts() if f.pred is Pred.IS_PLACED]


def test_the_plan_made_ahead_is_the_replan_when_the_kb_is_as_foreseen(planner: Planner) -> None:
    kb, goal, adopted = searching(planner)
    steps = list(adopted.steps)
    look = next(s for s in steps if s.action == "findObj")
    ahead = Foresight(Planner(time_limit_s=20.0))
    ahead.look_ahead([look], adopted.snapshot, lambda known: build_problem(goal, known))
    give_up_place(kb, look.args[0], look.args[1])
    problem = build_problem(goal, kb.snapshot())
    used = ahead.take(problem)
    assert used is not None and ahead.hits == 1
    assert [str(s) for s in used.steps] == [str(s) for s in planner.plan(problem).steps]


def test_a_kb_other_than_foreseen_gets_a_replan_of_its_own(planner: Planner) -> None:
    kb, goal, adopted = searching(planner)
    look = next(s for s in adopted.steps if s.action == "findObj")
    ahead = Foresight(Planner(time_limit_s=20.0))
    ahead.look_ahead([look], adopted.snapshot, lambda known: build_problem(goal, known))
    kb.believe(Fact(Pred.IS_PLACED, (look.args[0], look.args[1])), 5.0)  # it was there
    assert ahead.take(build_problem(goal, kb.snapshot())) is None
    assert ahead.misses == 1


def test_a_search_that_runs_out_takes_the_same_steps_with_foresight(planner: Planner) -> None:
    def actions(foresight: Planner | None) -> tuple[list[str], Executive]:
        spec = world(truth="    - {id: coke1, type: coke, on: dining_table}")
        robot = FakeRobot(spec)
        executive = Executive(kb_of(spec), robot, planner, foresight=foresight)
        assert executive.run(BRING_COKE_FROM_KITCHEN).status is not ev.OutcomeStatus.REJECTED
        return [str(s) for s in robot.executed], executive

    plain, _ = actions(None)
    ahead, executive = actions(Planner(time_limit_s=20.0))
    assert ahead == plain
    assert executive.foresight is not None and executive.foresight.hits >= 1
