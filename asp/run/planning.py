"""Plan and replan (paper section VI-B): from the KB as it is now to a plan in use.

Things that met the goal before the task began, doors the robot could not pass and
doors remembered blocked are left out of the problem; the planner (Algorithm 1)
reaches for another known instance or assumes one at the likeliest place not
searched yet. The plan's assumed instances and assumptions go into the KB before the
robot acts on them. No plan ends the task, saying why.
"""

from __future__ import annotations

import time

from asp.initial_state import Problem, build_problem
from asp.result import PlanResult, PlanStatus
from asp.run import events as ev
from asp.run.bookkeeping import Adopted, adopt, without
from asp.run.briefing import false_premise, next_look
from asp.run.context import Crew, End, labels
from asp.run.ending import end
from asp.run.report import goal_text, join, person_not_found_text
from asp.run.task import Task
from kb.facts import Pred
from kb.snapshot import KnowledgeSnapshot


def plan(crew: Crew, task: Task, reason: str | None, searching: bool = False) -> None:
    """Plan from the KB as it is now and adopt the plan, or end the task.

    ``reason`` None is the first plan; else why the robot replans (said with the new
    plan), and ``searching`` a search going on (said with where it looks next)."""
    if reason is not None and task.replans >= crew.limits.max_replans:
        raise End(
            end(
                crew,
                task,
                ev.OutcomeStatus.FAILED,
                f"I gave up after {task.replans} new plans without reaching the goal",
            )
        )
    problem, result, seconds = solve(crew, task)
    if not result.solved:
        raise End(no_plan(crew, task, result))
    adopted = adopt_plan(crew, task, problem, result)
    refs = task.refs(labels(task))
    if reason is None:
        premises = tuple(str(fact) for fact, _ in adopted.premises)
        crew.emit(ev.Planned(refs, premises, seconds))
    else:
        task.replans += 1
        if searching and (look := next_look(task, labels(task))):
            reason = f"{reason}; next I'll {look}"
        crew.emit(ev.Replanned(reason, refs, seconds, searching=searching))


def solve(
    crew: Crew, task: Task, snapshot: KnowledgeSnapshot | None = None
) -> tuple[Problem, PlanResult, float]:
    """Return the problem of the task on ``snapshot`` (default: the task's), its plan
    and the seconds it took (a plan made ahead while the robot looked counts)."""
    began = time.perf_counter()
    known = task.snapshot if snapshot is None else snapshot
    hidden = task.excluded | task.avoided
    problem = problem_of(task, known)
    ahead = crew.foresight.take(problem) if crew.foresight is not None else None
    result = ahead if ahead is not None else crew.planner.plan(problem)
    if not result.solved and task.remembered and not crew.stop.is_set():
        # no way round the doors blocked before: they may be clear by now
        task.remembered.clear()
        problem = build_problem(task.goal, without(known, *sorted(hidden)))
        result = crew.planner.plan(problem)
    seconds = time.perf_counter() - began
    crew.planning_s.append(seconds)
    return problem, result, seconds


def problem_of(task: Task, known: KnowledgeSnapshot) -> Problem:
    """Return the planning problem of the task, without what it leaves out."""
    hidden = task.excluded | task.avoided | task.remembered
    return build_problem(task.goal, without(known, *sorted(hidden)))


def no_plan(crew: Crew, task: Task, result: PlanResult) -> ev.Outcome:
    """Return the ending of a task with no plan left, saying why."""
    if crew.stop.is_set():
        return crew.stopped()
    if result.status is PlanStatus.TIMEOUT:
        return end(crew, task, ev.OutcomeStatus.TIMEOUT, result.explanation)
    shut_out = blocked_way(crew, task)
    if shut_out is not None:
        return end(crew, task, ev.OutcomeStatus.FAILED, shut_out)
    if task.looked_for:
        person, places = next(iter(task.looked_for.items()))
        reason = person_not_found_text(person, places, labels(task))
        return end(crew, task, ev.OutcomeStatus.FAILED, reason)
    if task.missing:
        return end(crew, task, ev.OutcomeStatus.FAILED, false_premise(task, task.snapshot))
    return end(crew, task, ev.OutcomeStatus.FAILED, result.explanation)


def blocked_way(crew: Crew, task: Task) -> str | None:
    """Return why the goal is out of reach when only the doors the robot could not pass
    in this task stand in its way ("I could not get into the bedroom to bring a coke to
    Alex: every door into it is blocked"), or None when they are not the reason."""
    if not task.avoided:
        return None
    hidden = task.excluded | task.remembered
    through = crew.planner.plan(build_problem(task.goal, without(task.snapshot, *sorted(hidden))))
    doors = [s for s in through.steps if s.action == "moveIn" and len(s.args) == 3]
    blocked = [s for s in doors if s.args[2] in task.avoided]
    if not through.solved or not blocked:
        return None
    label = labels(task)
    room = blocked[0].args[0]
    into = {
        str(f.args[0])
        for f in task.snapshot.believed_facts()
        if f.pred is Pred.DOOR and room in (str(f.args[1]), str(f.args[2]))
    }
    why = (
        "every door into it is blocked"
        if into and into <= task.avoided
        else f"I can't get through {join([label(d) for d in sorted(task.avoided)])}"
    )
    return f"I could not get into {label(room)} to {goal_text(task.goal, label)}: {why}"


def adopt_plan(crew: Crew, task: Task, problem: Problem, result: PlanResult) -> Adopted:
    """Register the plan's assumed instances and assumptions in the KB, then use it."""
    adopted = adopt(crew.kb, problem, result)
    task.snapshot = adopted.snapshot
    task.minted.extend(adopted.names.values())
    task.assumed.extend(fact for fact, _ in adopted.premises)
    task.instances = adopted.instance_ids(problem)
    task.set_plan(list(adopted.steps))
    for fact, source in adopted.premises:
        place = str(fact.args[1]) if len(fact.args) > 1 else None
        crew.emit(ev.Assumed(fact, place, source.value))
    crew.update_now(task)
    return adopted
