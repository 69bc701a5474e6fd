"""One planning request end to end: frames -> goal -> problem (Algorithm 1) -> plan."""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Iterable, Sequence

from asp.goals import Goal, make_goal
from asp.initial_state import Problem, build_problem
from asp.passing import passed_at as passed_at  # (where scripts have found it)
from asp.planner import Planner
from asp.result import PlanResult, PlanStep
from asp.view import KnowledgeView
from kb.frames import Frame
from kb.snapshot import KnowledgeSnapshot


def problem_for(frames: Iterable[Frame], snapshot: KnowledgeSnapshot) -> Problem:
    """Return the planning problem of ``frames``; GoalError says what is wrong."""
    view = KnowledgeView(snapshot)
    return build_problem(make_goal(frames, snapshot, view), snapshot, view=view)


def plan_frames(
    frames: Iterable[Frame], snapshot: KnowledgeSnapshot, planner: Planner
) -> PlanResult:
    """Return the plan for ``frames`` from ``snapshot``; GoalError for a bad command.

    The snapshot is only read: nothing planned here reaches the KB.
    """
    return plan_goal(frames, snapshot, planner)[1]


def plan_goal(
    frames: Iterable[Frame], snapshot: KnowledgeSnapshot, planner: Planner
) -> tuple[Goal, PlanResult]:
    """Return the goal ``frames`` stand for and its plan (see plan_frames)."""
    problem, result = plan_problem(frames, snapshot, planner)
    return problem.goal, result


def plan_problem(
    frames: Iterable[Frame], snapshot: KnowledgeSnapshot, planner: Planner
) -> tuple[Problem, PlanResult]:
    """Return the problem ``frames`` stand for (goal and initial state) and its plan."""
    began = time.perf_counter()
    problem = problem_for(frames, snapshot)
    prepared = time.perf_counter() - began
    result = planner.plan(problem)
    stats = dataclasses.replace(
        result.stats, prepare_s=prepared, time_s=result.stats.time_s + prepared
    )
    return problem, dataclasses.replace(result, stats=stats)


def met_from(problem: Problem, steps: Sequence[PlanStep]) -> list[int | None]:
    """Return, for each goal condition, the step from which it holds to the end of
    ``steps`` (0: from the start; None: not at the end): the order in which a person
    sees the parts of the task done."""
    states = [problem.init, *(step.expected_state_after for step in steps)]
    out: list[int | None] = []
    for requirement in problem.requirements:
        held = [requirement.met(state) for state in states]
        if not held[-1]:
            out.append(None)
            continue
        first = len(held) - 1
        while first > 0 and held[first - 1]:
            first -= 1
        out.append(first)
    return out
