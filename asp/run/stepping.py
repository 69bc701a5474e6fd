"""Execute the next step of the plan, and what follows from how it went.

A step that did what was expected moves the task on (and a newly seen thing may make a
better plan); one that failed is tried again once, or recovered from by a new plan
(a person not found where expected is searched for anew, a door that would not let the
robot through is gone round and remembered), or ends the task. A robot that is gone
or a skill that was stopped ends it at once.
"""

from __future__ import annotations

from asp.result import PlanStep
from asp.run import events as ev
from asp.run.acting import execute, record
from asp.run.bookkeeping import record_failure
from asp.run.context import Crew, End, labels
from asp.run.ending import cut_off, end, robot_gone
from asp.run.monitor import believed_state, effect_violation, met_conditions, violations
from asp.run.monitoring import look_for_chances
from asp.run.obstacles import passed
from asp.run.planning import plan, problem_of
from asp.run.recovery import Next, recover
from asp.run.task import Task
from kb.robot import SkillOutcome, SkillStatus
from kb.snapshot import KnowledgeSnapshot

LOOKS = frozenset({"findObj", "findPerson"})
"""Steps that look for something."""


def do_step(crew: Crew, task: Task) -> None:
    """Execute the next step and fold in what happened (the task moves on, or replans)."""
    step = task.steps[0]
    ref = task.ref_at(0, labels(task))
    attempt = task.failures.get(str(step), 0) + 1
    crew.update_now(task)
    crew.emit(ev.StepStarted(ref, attempt))
    snapshot = task.snapshot
    if crew.foresight is not None:  # the replan a search may need, while it looks
        crew.foresight.look_ahead(task.steps, snapshot, lambda k: problem_of(task, k))
    outcome = execute(crew, task, step, snapshot)
    task.steps_taken += 1
    if outcome.status is SkillStatus.LOST:
        # No StepFailed reason: the ending says "the simulator stopped", once.
        crew.emit(ev.StepFailed(ref, outcome.status.value, "", attempt))
        record(crew, task, ref, step, outcome, snapshot)
        raise End(robot_gone(crew, task, ref, outcome))
    if outcome.status in (SkillStatus.TIMEOUT, SkillStatus.STOPPED):
        crew.emit(ev.StepFailed(ref, outcome.status.value, outcome.reason, attempt))
        if step.action not in LOOKS:
            # a look cut short saw what it saw, not that the thing is not there: kept,
            # it would send the task carried on to search elsewhere
            record(crew, task, ref, step, outcome, snapshot)
        raise End(cut_off(crew, ref, outcome))
    new_things = record(crew, task, ref, step, outcome, snapshot)
    flaw = effect_violation(believed_state(task.snapshot), step)
    if outcome.ok and flaw is None:
        task.snapshot = passed(crew.kb, step, crew.clock(), task.snapshot)
        if step.action == "pickup":  # in hand: no longer a thing the robot lacks
            task.missing -= task.keys_of(step.args[0])
        # a place on the way the robot has now reached is behind it: a replan from
        # here does not go back to it ("go to the kitchen, then come back to me")
        # (and only once what was said before it is done: "give Mary the remote, then
        # come back to me, then put a cup on my desk" starts beside me)
        met = met_conditions(task.goal, task.snapshot, task.excluded)
        task.goal = task.goal.past_waypoint(believed_state(task.snapshot), met)
        # on to the next step before saying this one is done: a "why?" asked on hearing
        # it is about the next step, as it is a moment later (and in a replay)
        task.advance()
        crew.update_now(task)
        crew.emit(ev.StepDone(ref, outcome.duration_s))
        if not violations(believed_state(task.snapshot), task.steps):
            look_for_chances(crew, task, new_things)
        return
    task.failures[str(step)] = attempt
    if not outcome.ok:
        crew.emit(ev.StepFailed(ref, outcome.status.value, outcome.reason, attempt))
    if flaw is not None:
        # a step that failed said why; one that said it worked and did not gets a line
        reason = "" if not outcome.ok else f"I meant to {ref.text}, but it did not work out"
        crew.emit(ev.Conflict(ref, flaw.atoms, False, ev.ConflictKind.EFFECT, reason))
    after_failure(crew, task, step, outcome, attempt, snapshot)


def after_failure(
    crew: Crew,
    task: Task,
    step: PlanStep,
    outcome: SkillOutcome,
    attempt: int,
    before: KnowledgeSnapshot,
) -> None:
    """Try the step again, replan around what the failure showed, or end the task."""
    fits = not violations(believed_state(task.snapshot), [step])
    decision = recover(
        step.action,
        step.args,
        outcome,
        attempt,
        fits=fits,
        looked_for=task.looked_for,
        before=before,
        label=labels(task),
    )
    if decision.next is Next.RETRY:
        return  # the next turn of the loop tries the same step again
    if decision.next is Next.GIVE_UP:
        raise End(end(crew, task, ev.OutcomeStatus.FAILED, decision.reason))
    if decision.missed is not None:  # they moved: search as for someone never seen
        task.looked_for.setdefault(decision.missed.person, []).append(decision.missed.place)
    if decision.door is not None:  # a door it could not pass: go round it, remember it
        task.avoided.add(decision.door)
    task.snapshot = record_failure(
        crew.kb,
        before,
        task.snapshot,
        crew.clock(),
        missed=decision.missed,
        door=decision.door,
    )
    if decision.missed is not None:  # a search going on: one line, and where next
        plan(crew, task, reason=outcome.reason, searching=True)
        return
    plan(crew, task, reason=decision.reason, searching=decision.searching)
