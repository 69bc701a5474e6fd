"""One skill on the robot, and what it saw into the KB (the "execute" of the loop).

A step runs under a watchdog; its report reaches the person in their words; what the
robot observed is folded into the KB in one transaction, and the task keeps the KB as
it is after the step.
"""

from __future__ import annotations

import dataclasses
import logging

from asp.result import PlanStep
from asp.run import events as ev
from asp.run.bookkeeping import record_step
from asp.run.context import Crew, End
from asp.run.plain_words import in_plain_words
from asp.run.report import Labels, step_text
from asp.run.steps import execute_with_watchdog, robot_step
from asp.run.task import Task
from kb.facts import FactError
from kb.robot import SkillOutcome
from kb.snapshot import KnowledgeSnapshot
from kb.store import KnowledgeBaseError

log = logging.getLogger(__name__)


def execute(crew: Crew, task: Task, step: PlanStep, snapshot: KnowledgeSnapshot) -> SkillOutcome:
    """Run ``step`` on the robot and return its outcome, its reason in plain words."""
    outcome = execute_with_watchdog(
        crew.robot,
        robot_step(step, snapshot, task.constraints()),
        crew.limits.step_timeout_s,
        crew.limits.watchdog_grace_s,
        crew.stop,
    )
    # the robot's report reaches the person: in their words, not the step's atom
    # ("moveTo(cupboard, kitchen) was stopped") or the KB's ids
    atom = f"{step.action}({', '.join(step.args)})"
    said = outcome.reason.replace(atom, step_text(step.action, step.args, Labels(snapshot)))
    return dataclasses.replace(outcome, reason=in_plain_words(said, snapshot))


def record(
    crew: Crew,
    task: Task,
    ref: ev.StepRef,
    step: PlanStep,
    outcome: SkillOutcome,
    before: KnowledgeSnapshot,
) -> tuple[str, ...]:
    """Fold the step into the KB, all or nothing; return the things newly placed.

    The task keeps the KB as it is after the step (``task.snapshot``)."""
    try:
        later = crew.robot.observe()
    except Exception as error:  # the robot's fault: what the outcome carries still counts
        log.warning("the robot could not report its observations: %s", error)
        later = ()
    # A robot may report the same observation in the outcome and from observe().
    observations = tuple(dict.fromkeys((*outcome.observations, *later)))
    try:
        recorded = record_step(crew.kb, step, outcome, observations, before)
    except (KnowledgeBaseError, FactError) as error:
        reason = f"I could not record what I saw, so I stopped: {error}"
        # no way back: what the robot sees can no longer be kept on the way
        raise End(crew.failed(task, ev.OutcomeStatus.FAILED, reason, None)) from None
    task.snapshot = recorded.snapshot
    folded = recorded.folded
    task.searched.extend(p for p in recorded.searched if p not in task.searched)
    for fact in folded.gone:
        task.missing.update(task.keys_of(str(fact.args[0])))
    gone = tuple(str(f) for f in folded.gone)
    crew.emit(ev.Observed(ref, folded.seen, folded.new, gone, recorded.searched))
    return recorded.fresh
