"""The planner's plans are as short as a breadth-first search over the operators finds.

The search uses only the action models (asp/actions.py), never clingo: it checks the
encoding and its search-control constraints against the models on tiny worlds.
"""

from __future__ import annotations

import itertools
from collections import deque
from types import SimpleNamespace
from typing import Any

import clingo
import pytest
from asp_worlds import coke_on, fact, two_rooms

from asp.actions import ACTIONS, ActionModelError, Operator, is_rigid
from asp.initial_state import Problem
from asp.planner import Planner
from asp.request import problem_for
from kb.frames import Action, Attr, Frame, Modifier
from kb.snapshot import KnowledgeSnapshot


def operators(problem: Problem) -> list[Operator]:
    rigid = frozenset(a for a in problem.init if is_rigid(a))
    found = []
    for model in ACTIONS.values():
        domains = [problem.domains[p.kind] for p in model.params]
        for args in itertools.product(*domains):
            try:
                op = model.ground(tuple(args), rigid)
            except ActionModelError:
                continue
            if all(p in rigid for p in op.preconditions if is_rigid(p)):
                found.append(op)
    return found


def shortest_length(problem: Problem, limit: int = 16) -> int | None:
    ops = operators(problem)
    start = problem.init
    seen = {start}
    queue = deque([(start, 0)])
    while queue:
        state, depth = queue.popleft()
        if problem.goal_met(state):
            return depth
        if depth == limit:
            continue
        for op in ops:
            if op.applicable(state):
                nxt = op.apply(state)
                if nxt not in seen:
                    seen.add(nxt)
                    queue.append((nxt, depth + 1))
    return None


def three_rooms(**kwargs: object) -> KnowledgeSnapshot:
    entities, facts = coke_on("fridge", "kitchen")
    extra = [("garden", "room"), ("door2", "door"), ("bench", "chair"), ("mary", "female", "Mary")]
    more = [
        fact("door", "door2", "kitchen", "garden"),
        fact("open", "door2"),
        fact("inRoom", "bench", "garden"),
        fact("placement", "bench"),
    ]
    return two_rooms(
        entities + extra, facts + more, assumptions=[fact("isNear", "mary", "bench")], **kwargs
    )  # type: ignore[arg-type]


TASKS = {
    "bring a known coke": [Frame(Action.BRING, object="coke")],
    "give mary the coke": [Frame(Action.GIVE, object="coke1", goal="mary")],
    "give mary two cokes": [
        Frame(
            Action.GIVE, object="coke", goal="mary", modifiers=(Modifier(Attr.NUMBER, "coke", 2),)
        )
    ],
    "put the coke on the bench": [Frame(Action.PUT, object="coke1", goal="bench")],
    "get a cup, go to the garden, give it to mary": [
        Frame(Action.GET, object="cup"),
        Frame(Action.MOVE, goal="garden"),
        Frame(Action.GIVE, object="cup", goal="mary"),
    ],
    "bring a coke and give mary a cup": [
        Frame(Action.BRING, object="coke"),
        Frame(Action.GIVE, object="cup", goal="mary"),
    ],
    "find mary": [Frame(Action.FIND, object="mary")],
}


@pytest.mark.parametrize("name", sorted(TASKS))
def test_the_plan_is_as_short_as_breadth_first_search_finds(name: str) -> None:
    problem = problem_for(TASKS[name], three_rooms())
    result = Planner().plan(problem)
    assert result.solved
    assert len(result.steps) == shortest_length(problem)


def test_with_a_closed_door_the_plan_is_still_shortest() -> None:
    problem = problem_for(TASKS["bring a known coke"], three_rooms(door_open=False))
    result = Planner().plan(problem)
    assert len(result.steps) == shortest_length(problem)


@pytest.mark.parametrize("name", sorted(TASKS))
def test_room_to_room_travel_finds_plans_as_short_as_door_by_door(name: str) -> None:
    problem = problem_for(TASKS[name], three_rooms())
    result = Planner(room_travel_from=1).plan(problem)
    assert result.solved
    assert len(result.steps) == shortest_length(problem)


def test_a_trip_through_two_doors_is_one_planning_step_and_two_moveins() -> None:
    problem = problem_for([Frame(Action.MOVE, goal="garden")], three_rooms())
    result = Planner(room_travel_from=1).plan(problem)
    assert result.stats.horizon == 1
    assert [str(s) for s in result.steps] == [
        "moveIn(kitchen,study,door1)",
        "moveIn(garden,kitchen,door2)",
    ]
    assert [s.t for s in result.steps] == [1, 2]


def test_room_to_room_travel_still_opens_a_closed_door() -> None:
    problem = problem_for(TASKS["bring a known coke"], three_rooms(door_open=False))
    result = Planner(room_travel_from=1).plan(problem)
    assert "openDoor" in [s.action for s in result.steps]
    assert len(result.steps) == shortest_length(problem)


class CutShort(clingo.Control):
    """A solver whose optimisation is cut off right after the first model."""

    def solve(self, *args: Any, **kwargs: Any) -> Any:
        result = super().solve(*args, **kwargs)
        return SimpleNamespace(interrupted=True, satisfiable=result.satisfiable)


def test_room_to_room_the_best_plan_so_far_serves_when_time_runs_out() -> None:
    problem = problem_for(TASKS["give mary the coke"], three_rooms())
    planner = Planner(room_travel_from=1, control_factory=lambda args: CutShort(list(args)))
    result = planner.plan(problem)
    assert result.solved
    assert not result.stats.optimal
