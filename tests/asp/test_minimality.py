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
from asp_worlds import coke_on, fact, snapshot, two_rooms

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


def cups_world() -> KnowledgeSnapshot:
    """Return three_rooms with a cup on the kitchen table and one on the garden bench."""
    cups = [("cup1", "kitchen_table", "kitchen"), ("cup2", "bench", "garden")]
    entities, facts = coke_on("fridge", "kitchen")
    entities += [("garden", "room"), ("door2", "door"), ("bench", "chair"),
                 ("mary", "female", "Mary")] + [(cup, "cup") for cup, _, _ in cups]
    facts += [fact("door", "door2", "kitchen", "garden"), fact("open", "door2"),
              fact("inRoom", "bench", "garden"), fact("placement", "bench")]
    for cup, place, room in cups:
        facts += [fact("isPlaced", cup, place), fact("inRoom", cup, room), fact("graspable", cup)]
    return two_rooms(entities, facts, assumptions=[fact("isNear", "mary", "bench")])  # type: ignore[arg-type]


MARY_A_CUP = Frame(Action.GIVE, object="cup", goal="mary")
JAMIE_A_CUP = Frame(Action.GIVE, object="cup", goal="jamie")
CHOICES = {
    "give mary a cup": [MARY_A_CUP],
    "give mary a cup and bring the coke": [MARY_A_CUP, Frame(Action.BRING, object="coke")],
    "give mary a cup and jamie a cup": [MARY_A_CUP, JAMIE_A_CUP],
    "give mary and jamie a cup, bring the coke": [
        MARY_A_CUP, JAMIE_A_CUP, Frame(Action.BRING, object="coke")
    ],
}
"""Each "a cup" may be either cup: the lower bound counts a give and a pickup for it."""


@pytest.mark.parametrize("room_travel_from", [1, 100])
@pytest.mark.parametrize("name", sorted(CHOICES))
def test_a_choice_of_things_to_deliver_still_gets_a_shortest_plan(
    name: str, room_travel_from: int
) -> None:
    problem = problem_for(CHOICES[name], cups_world())
    result = Planner(room_travel_from=room_travel_from).plan(problem)
    assert len(result.steps) == shortest_length(problem, limit=20)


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


def corridor_world(length: int) -> KnowledgeSnapshot:
    """Return rooms r0 .. r(2*length) in a row, and a side room off the middle one.

    The coke on r0 is for Mary at the far end; the beer halfway is for James in the
    side room. Setting the coke down halfway to carry the beer is 1 step shorter than
    either order of the two deliveries (with length 5: 22 steps against 23).
    """
    rooms = [f"r{i}" for i in range(2 * length + 1)] + ["side"]
    middle = f"r{length}"
    entities: list[tuple[str, ...]] = [("robot", "robot"), ("mary", "female", "Mary"),
                                       ("james", "male", "James"), ("coke1", "coke"),
                                       ("beer1", "beer")]
    facts = [fact("inRoom", "robot", "r0"), fact("isNear", "robot", "table_r0"),
             fact("empty", "hand"), fact("inRoom", "mary", rooms[-2]),
             fact("inRoom", "james", "side")]
    for room in rooms:
        entities += [(room, "room"), (f"table_{room}", "table")]
        facts += [fact("inRoom", f"table_{room}", room), fact("placement", f"table_{room}")]
    joins = [(f"r{i}", f"r{i + 1}") for i in range(2 * length)] + [(middle, "side")]
    for first, second in joins:
        door = f"door_{first}_{second}"
        entities.append((door, "door"))
        facts += [fact("door", door, first, second), fact("open", door)]
    for thing, room in (("coke1", "r0"), ("beer1", middle)):
        facts += [fact("isPlaced", thing, f"table_{room}"), fact("inRoom", thing, room),
                  fact("graspable", thing)]
    return snapshot(entities, facts, speaker="mary")  # type: ignore[arg-type]


CORRIDOR_TASK = [Frame(Action.GIVE, object="coke1", goal="mary"),
                 Frame(Action.GIVE, object="beer1", goal="james")]


def test_door_by_door_the_plan_may_set_a_thing_down_on_the_way() -> None:
    problem = problem_for(CORRIDOR_TASK, corridor_world(5))
    result = Planner(room_travel_from=100).plan(problem)
    assert len(result.steps) == 22
    assert "putdown" in [s.action for s in result.steps]
    assert result.stats.proved_shortest


def test_room_to_room_a_plan_is_not_proved_shortest_unless_asked() -> None:
    problem = problem_for(CORRIDOR_TASK, corridor_world(5))
    result = Planner(room_travel_from=1).plan(problem)
    assert result.solved and not result.stats.proved_shortest


def test_room_to_room_the_proof_finds_the_shorter_plan_door_by_door() -> None:
    problem = problem_for(CORRIDOR_TASK, corridor_world(5))
    result = Planner(room_travel_from=1, prove=True).plan(problem)
    assert len(result.steps) == 22
    assert result.stats.room_travel and result.stats.proved_shortest


def test_room_to_room_a_plan_no_shorter_one_beats_is_proved_shortest() -> None:
    problem = problem_for(TASKS["give mary the coke"], three_rooms())
    result = Planner(room_travel_from=1, prove=True).plan(problem)
    assert len(result.steps) == shortest_length(problem)
    assert result.stats.proved_shortest


def test_room_to_room_a_proof_cut_short_leaves_the_plan_unproved() -> None:
    made: list[clingo.Control] = []

    def factory(args: Any) -> clingo.Control:
        # the second solver is the check door by door: it is stopped at once
        made.append(CutShort(list(args)) if made else clingo.Control(list(args)))
        return made[-1]

    problem = problem_for(CORRIDOR_TASK, corridor_world(5))
    result = Planner(room_travel_from=1, prove=True, control_factory=factory).plan(problem)
    assert len(made) == 2
    assert len(result.steps) == 23 and not result.stats.proved_shortest
