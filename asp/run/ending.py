"""How a task ends: reached, or back with the speaker to say why not (issue 14).

Every ending that is not success first goes back to the person speaking (or says why
it cannot), then reports what the robot tried, where it looked and what it holds. A
robot that is gone (its simulator stopped) ends at once, saying so once.
"""

from __future__ import annotations

from asp.run import events as ev
from asp.run.acting import execute, record
from asp.run.context import Crew, labels
from asp.run.homecoming import (
    STOPPED_ON_THE_WAY,
    ending,
    gone_reason,
    not_back_text,
    stuck_text,
    way_back,
)
from asp.run.report import step_text
from asp.run.task import Task
from kb.robot import SkillOutcome, SkillStatus


def end(
    crew: Crew, task: Task, status: ev.OutcomeStatus, reason: str, *, go_back: bool = True
) -> ev.Outcome:
    """End the task; a failure first goes back to the speaker, then reports it."""
    if status is ev.OutcomeStatus.REACHED:
        crew.emit(ev.GoalReached(reason))
        return ev.Outcome(status, reason)
    back = go_to_speaker(crew, task) if go_back else None
    return crew.failed(task, status, reason, back)


def go_to_speaker(crew: Crew, task: Task) -> str | None:
    """Go back to the person speaking to report; return why not, None if there."""
    steps, why_not = way_back(task.snapshot, crew.planner)
    label = labels(task)
    for index, step in enumerate(steps):
        if crew.stop.is_set():
            return STOPPED_ON_THE_WAY
        ref = ev.StepRef(index, step.action, step.args, step_text(step.action, step.args, label))
        crew.emit(ev.StepStarted(ref))
        before = task.snapshot
        outcome = execute(crew, task, step, before)
        task.steps_taken += 1
        record(crew, task, ref, step, outcome, before)
        if not outcome.ok:
            said = "" if outcome.status is SkillStatus.LOST else outcome.reason  # said once
            crew.emit(ev.StepFailed(ref, outcome.status.value, said))
            return not_back_text(task.snapshot, outcome.reason)
        crew.emit(ev.StepDone(ref, outcome.duration_s))
    return why_not


def robot_gone(crew: Crew, task: Task, ref: ev.StepRef, outcome: SkillOutcome) -> ev.Outcome:
    """The robot cannot go on (its simulator stopped): end now, nothing retried."""
    snapshot = task.snapshot
    reason = gone_reason(ref.text, outcome.reason)
    reason = ending(reason, snapshot, task.searched, stuck_text(snapshot))
    crew.emit(ev.GoalFailed(reason))
    return ev.Outcome(ev.OutcomeStatus.FAILED, reason)


def cut_off(crew: Crew, ref: ev.StepRef, outcome: SkillOutcome) -> ev.Outcome:
    """A skill that was stopped, or that stopped answering: the task ends there."""
    if outcome.status is SkillStatus.STOPPED or crew.stop.is_set():
        return crew.stopped()
    reason = f"the robot stopped answering while trying to {ref.text}: {outcome.reason}"
    crew.emit(ev.Stopped(reason))
    return ev.Outcome(ev.OutcomeStatus.TIMEOUT, reason)
