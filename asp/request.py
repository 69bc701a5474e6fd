"""One planning request end to end: frames -> goal -> problem (Algorithm 1) -> plan."""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Iterable

from asp.goals import Goal, make_goal
from asp.initial_state import Problem, build_problem
from asp.planner import Planner
from asp.result import PlanResult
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
    began = time.perf_counter()
    problem = problem_for(frames, snapshot)
    prepared = time.perf_counter() - began
    result = planner.plan(problem)
    stats = dataclasses.replace(
        result.stats, prepare_s=prepared, time_s=result.stats.time_s + prepared
    )
    return problem.goal, dataclasses.replace(result, stats=stats)
