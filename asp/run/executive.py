"""The executive: plan, execute, monitor, replan (paper section VI-B).

Each step runs on the robot (with a watchdog); everything observed goes into the KB in
one transaction per step; before each step the monitor checks the preconditions of the
current step and of every later one against what is now believed, and after it the
step's expected effects. A conflict means a new plan from the fresh state; a newly
seen thing that serves the goal (scenario 4) means a new plan if that rests on fewer
assumptions or is shorter. When
an object is missing the planner (Algorithm 1) reaches for another known instance or
assumes one at the likeliest place not searched yet, so each place is assumed at most
once per task. A failed grasp is tried again once; a person not found where expected
is searched for anew (asp/run/whereabouts.py). Every ending that is not success goes back
to the speaker and says why, where the robot looked and what it holds; a robot that is
gone (its simulator stopped) ends the task at once, saying so once.

Events go to the listeners passed in; ``request_stop`` and ``explain`` may be called
from any thread while ``run`` works.
"""

from __future__ import annotations

import dataclasses
import logging
import threading
import time
from collections.abc import Callable, Sequence

from asp.goals import Goal, GoalError, make_goal
from asp.initial_state import Problem, build_problem
from asp.planner import Planner
from asp.result import PlanResult, PlanStatus, PlanStep
from asp.run import events as ev
from asp.run.bookkeeping import (
    Adopted,
    adopt,
    forget,
    record_failure,
    record_step,
    start_task,
    without,
)
from asp.run.briefing import Now, conflicts_of, false_premise, next_look, now_of, search_miss
from asp.run.foresight import Foresight
from asp.run.homecoming import (
    STOPPED_ON_THE_WAY,
    ending,
    gone_reason,
    not_back_text,
    stuck_text,
    way_back,
)
from asp.run.monitor import (
    Violation,
    already_done,
    believed_state,
    effect_violation,
    goal_holds,
    meeting,
    violations,
)
from asp.run.obstacles import blocked_doors, passed
from asp.run.opportunity import first_chance, weigh
from asp.run.plain_words import in_plain_words
from asp.run.recovery import Next, recover
from asp.run.report import (
    Labels,
    explain_step,
    join,
    met_text,
    person_not_found_text,
    step_text,
)
from asp.run.steps import execute_with_watchdog, robot_step
from asp.run.task import Limits, Task
from kb.facts import FactError
from kb.frames import Frame
from kb.robot import Robot, SkillOutcome, SkillStatus
from kb.snapshot import KnowledgeSnapshot
from kb.store import KnowledgeBase, KnowledgeBaseError

log = logging.getLogger(__name__)

OutcomeStatus = ev.OutcomeStatus
Outcome = ev.Outcome



_LOOKS = frozenset({"findObj", "findPerson"})
"""Steps that look for something."""

class _End(Exception):
    """Raised inside a task to end it with ``outcome``."""

    def __init__(self, outcome: Outcome) -> None:
        super().__init__(outcome.reason)
        self.outcome = outcome


class Executive:
    """Runs tasks on one robot against one KB; one task at a time."""

    def __init__(
        self,
        kb: KnowledgeBase,
        robot: Robot,
        planner: Planner,
        listeners: Sequence[ev.Listener] = (),
        limits: Limits | None = None,
        clock: Callable[[], float] = time.monotonic,
        age: bool = True,
        foresight: Planner | None = None,
    ) -> None:
        """``foresight``: a second planner, to plan a search's next step while the robot
        looks (asp/run/foresight.py); None plans every replan when it is needed."""
        self.kb = kb
        self.robot = robot
        self.planner = planner
        self.listeners = list(listeners)
        self.limits = limits or Limits()
        self.clock = clock
        self.age = age
        """Whether object sightings of earlier tasks become assumptions at a task's start."""
        self._stop = threading.Event()
        self._lock = threading.Lock()
        self._running = threading.Lock()
        self._now = Now()
        self.last_planning_s: list[float] = []
        """Time of every (re)planning call of the last task, for benchmarks."""
        self.foresight = Foresight(foresight) if foresight is not None else None

    # -- from any thread ------------------------------------------------------------

    def request_stop(self) -> None:
        """Stop the task at the next step boundary, interrupting the running skill."""
        self._stop.set()
        self.planner.interrupt()
        if self.foresight is not None:
            self.foresight.planner.interrupt()
        self.robot.stop()

    def explain(self) -> str:
        """Return the current step, the goal it serves and the assumptions it rests on."""
        with self._lock:
            now = self._now
        return explain_step(now.step, now.position, now.goal, now.assumptions)

    # -- the task -------------------------------------------------------------------

    def run(self, task: Goal | Sequence[Frame]) -> Outcome:
        """Execute a goal (or the frames of a command) and return how it ended.

        A second call while one runs is rejected: stop the first task, then start.
        """
        if not self._running.acquire(blocking=False):
            return Outcome(OutcomeStatus.REJECTED, "I am busy with another task: stop it first")
        try:
            return self._run_task(task)
        finally:
            self._running.release()

    def _run_task(self, task: Goal | Sequence[Frame]) -> Outcome:
        self._stop.clear()
        self.last_planning_s = []
        began = self.clock()
        try:
            known = start_task(self.kb, self.age)
            goal = task if isinstance(task, Goal) else make_goal(task, known)
        except GoalError as error:
            return Outcome(OutcomeStatus.REJECTED, str(error), candidates=error.candidates)
        except KnowledgeBaseError as error:
            return Outcome(OutcomeStatus.FAILED, f"the knowledge base failed ({error})")
        state = Task(goal=goal, deadline=began + self.limits.task_timeout_s, snapshot=known)
        state.remembered = blocked_doors(known)
        state.excluded = already_done(goal, known)
        try:
            outcome = self._run(state)
        except _End as end:
            outcome = end.outcome
        except KnowledgeBaseError as error:
            reason = f"I stopped: the knowledge base failed ({error})"
            self._emit(ev.GoalFailed(reason))
            outcome = Outcome(OutcomeStatus.FAILED, reason)
        finally:
            self._forget_task(state)
            if self.foresight is not None:
                self.foresight.drop()
            with self._lock:
                self._now = Now()
        return state.costed(outcome, self.clock() - began)

    def _run(self, task: Task) -> Outcome:
        if self._goal_holds(task):  # "the red book" Mary has already: nothing to do
            label = self._labels(task)
            speaker = task.snapshot.speaker
            met = [
                met_text(c, meeting(task.goal, c, task.snapshot, task.excluded), label, speaker)
                for c in task.goal.conditions
            ]
            reason = f"done: {join(met)}; there was nothing to do"
            return self._end(task, OutcomeStatus.REACHED, reason)
        self._plan(task, reason=None)
        while True:
            self._check_limits(task)
            # The one read of the KB that is not after a write of the executive's own:
            # the person may have told it something from the chat's thread meanwhile
            # (a hint where to look, mid-task), so each turn of the loop reads it afresh.
            task.snapshot = self.kb.snapshot()
            if not task.steps:
                if self._goal_holds(task):
                    return self._end(task, OutcomeStatus.REACHED, f"done: {task.goal_words}")
                self._plan(task, reason="the plan is done but the goal does not hold yet")
                continue
            found = violations(believed_state(task.snapshot), task.steps)
            if found:
                miss = search_miss(task, found, self._labels(task))
                reason = self._report_conflicts(task, found, said=miss is None)
                self._plan(task, reason=miss or reason, searching=miss is not None)
                continue
            self._do_step(task)

    def _check_limits(self, task: Task) -> None:
        if self._stop.is_set():
            self._emit(ev.Stopped("stopped by the user"))
            raise _End(Outcome(OutcomeStatus.STOPPED, "stopped by the user"))
        if self.clock() > task.deadline:
            reason = (
                f"I ran out of time ({self.limits.task_timeout_s:g} s) before {task.goal_words}"
            )
            raise _End(self._end(task, OutcomeStatus.TIMEOUT, reason))

    def _end(
        self, task: Task, status: OutcomeStatus, reason: str, *, go_back: bool = True
    ) -> Outcome:
        """End the task; a failure first goes back to the speaker, then reports it."""
        if status is OutcomeStatus.REACHED:
            self._emit(ev.GoalReached(reason))
            return Outcome(status, reason)
        back = self._go_to_speaker(task) if go_back else None
        reason = ending(reason, task.snapshot, task.searched, back)
        self._emit(ev.GoalFailed(reason))
        return Outcome(status, reason)

    # -- planning ---------------------------------------------------------------------

    def _plan(self, task: Task, reason: str | None, searching: bool = False) -> None:
        """Plan from the KB as it is now and adopt the plan, or end the task."""
        if reason is not None and task.replans >= self.limits.max_replans:
            raise _End(
                self._end(
                    task,
                    OutcomeStatus.FAILED,
                    f"I gave up after {task.replans} new plans without reaching the goal",
                )
            )
        problem, result, seconds = self._solve(task)
        if not result.solved:
            raise _End(self._no_plan(task, result))
        adopted = self._adopt(task, problem, result)
        refs = task.refs(self._labels(task))
        if reason is None:
            premises = tuple(str(fact) for fact, _ in adopted.premises)
            self._emit(ev.Planned(refs, premises, seconds))
        else:
            task.replans += 1
            if searching and (look := next_look(task, self._labels(task))):
                reason = f"{reason}; next I'll {look}"
            self._emit(ev.Replanned(reason, refs, seconds, searching=searching))

    def _solve(
        self, task: Task, snapshot: KnowledgeSnapshot | None = None
    ) -> tuple[Problem, PlanResult, float]:
        began = time.perf_counter()
        known = task.snapshot if snapshot is None else snapshot
        hidden = task.excluded | task.avoided
        problem = self._problem(task, known)
        ahead = self.foresight.take(problem) if self.foresight is not None else None
        result = ahead if ahead is not None else self.planner.plan(problem)
        if not result.solved and task.remembered and not self._stop.is_set():
            # no way round the doors blocked before: they may be clear by now
            task.remembered.clear()
            problem = build_problem(task.goal, without(known, *sorted(hidden)))
            result = self.planner.plan(problem)
        seconds = time.perf_counter() - began
        self.last_planning_s.append(seconds)
        return problem, result, seconds

    def _problem(self, task: Task, known: KnowledgeSnapshot) -> Problem:
        hidden = task.excluded | task.avoided | task.remembered
        return build_problem(task.goal, without(known, *sorted(hidden)))

    def _no_plan(self, task: Task, result: PlanResult) -> Outcome:
        if self._stop.is_set():
            self._emit(ev.Stopped("stopped by the user"))
            return Outcome(OutcomeStatus.STOPPED, "stopped by the user")
        if result.status is PlanStatus.TIMEOUT:
            return self._end(task, OutcomeStatus.TIMEOUT, result.explanation)
        if task.looked_for:
            person, places = next(iter(task.looked_for.items()))
            reason = person_not_found_text(person, places, self._labels(task))
            return self._end(task, OutcomeStatus.FAILED, reason)
        if task.missing:
            reason = false_premise(task, task.snapshot)
            return self._end(task, OutcomeStatus.FAILED, reason)
        return self._end(task, OutcomeStatus.FAILED, result.explanation)

    def _adopt(self, task: Task, problem: Problem, result: PlanResult) -> Adopted:
        """Register the plan's assumed instances and assumptions in the KB, then use it."""
        adopted = adopt(self.kb, problem, result)
        task.snapshot = adopted.snapshot
        task.minted.extend(adopted.names.values())
        task.assumed.extend(fact for fact, _ in adopted.premises)
        task.instances = adopted.instance_ids(problem)
        task.set_plan(list(adopted.steps))
        for fact, source in adopted.premises:
            place = str(fact.args[1]) if len(fact.args) > 1 else None
            self._emit(ev.Assumed(fact, place, source.value))
        self._update_now(task)
        return adopted

    def _goal_holds(self, task: Task) -> bool:
        return goal_holds(task.goal, task.snapshot, task.excluded)

    # -- one step ---------------------------------------------------------------------

    def _do_step(self, task: Task) -> None:
        step = task.steps[0]
        ref = task.ref_at(0, self._labels(task))
        attempt = task.failures.get(str(step), 0) + 1
        self._update_now(task)
        self._emit(ev.StepStarted(ref, attempt))
        snapshot = task.snapshot
        if self.foresight is not None:  # the replan a search may need, while it looks
            self.foresight.look_ahead(task.steps, snapshot, lambda k: self._problem(task, k))
        outcome = self._execute(task, step, snapshot)
        task.steps_taken += 1
        if outcome.status is SkillStatus.LOST:
            # No StepFailed reason: the ending says "the simulator stopped", once.
            self._emit(ev.StepFailed(ref, outcome.status.value, "", attempt))
            self._record(task, ref, step, outcome, snapshot)
            raise _End(self._robot_gone(task, ref, outcome))
        if outcome.status in (SkillStatus.TIMEOUT, SkillStatus.STOPPED):
            self._emit(ev.StepFailed(ref, outcome.status.value, outcome.reason, attempt))
            if step.action not in _LOOKS:
                # a look cut short saw what it saw, not that the thing is not there: kept,
                # it would send the task carried on to search elsewhere
                self._record(task, ref, step, outcome, snapshot)
            raise _End(self._cut_off(ref, outcome))
        new_things = self._record(task, ref, step, outcome, snapshot)
        flaw = effect_violation(believed_state(task.snapshot), step)
        if outcome.ok and flaw is None:
            task.snapshot = passed(self.kb, step, self.clock(), task.snapshot)
            # on to the next step before saying this one is done: a "why?" asked on hearing
            # it is about the next step, as it is a moment later (and in a replay)
            task.advance()
            self._update_now(task)
            self._emit(ev.StepDone(ref, outcome.duration_s))
            if not violations(believed_state(task.snapshot), task.steps):
                self._look_for_chances(task, new_things)
            return
        task.failures[str(step)] = attempt
        if not outcome.ok:
            self._emit(ev.StepFailed(ref, outcome.status.value, outcome.reason, attempt))
        if flaw is not None:
            reason = "expected effects did not happen"
            self._emit(ev.Conflict(ref, flaw.atoms, False, ev.ConflictKind.EFFECT, reason))
        self._after_failure(task, step, outcome, attempt, snapshot)

    def _execute(self, task: Task, step: PlanStep, snapshot: KnowledgeSnapshot) -> SkillOutcome:
        outcome = execute_with_watchdog(
            self.robot,
            robot_step(step, snapshot, task.constraints()),
            self.limits.step_timeout_s,
            self.limits.watchdog_grace_s,
            self._stop,
        )
        # the robot's report reaches the person: in their words, not the step's atom
        # ("moveTo(cupboard, kitchen) was stopped") or the KB's ids
        atom = f"{step.action}({', '.join(step.args)})"
        said = outcome.reason.replace(atom, step_text(step.action, step.args, Labels(snapshot)))
        return dataclasses.replace(outcome, reason=in_plain_words(said, snapshot))

    def _record(
        self,
        task: Task,
        ref: ev.StepRef,
        step: PlanStep,
        outcome: SkillOutcome,
        before: KnowledgeSnapshot,
    ) -> tuple[str, ...]:
        """Fold the step into the KB, all or nothing; return the things newly placed.

        The task keeps the KB as it is after the step (``task.snapshot``)."""
        try:
            later = self.robot.observe()
        except Exception as error:  # the robot's fault: what the outcome carries still counts
            log.warning("the robot could not report its observations: %s", error)
            later = ()
        # A robot may report the same observation in the outcome and from observe().
        observations = tuple(dict.fromkeys((*outcome.observations, *later)))
        try:
            recorded = record_step(self.kb, step, outcome, observations, before)
        except (KnowledgeBaseError, FactError) as error:
            reason = f"I could not record what I saw, so I stopped: {error}"
            raise _End(self._end(task, OutcomeStatus.FAILED, reason, go_back=False)) from None
        task.snapshot = recorded.snapshot
        folded = recorded.folded
        task.searched.extend(p for p in recorded.searched if p not in task.searched)
        for fact in folded.gone:
            task.missing.update(task.keys_of(str(fact.args[0])))
        gone = tuple(str(f) for f in folded.gone)
        self._emit(ev.Observed(ref, folded.seen, folded.new, gone, recorded.searched))
        return recorded.fresh

    def _after_failure(
        self,
        task: Task,
        step: PlanStep,
        outcome: SkillOutcome,
        attempt: int,
        before: KnowledgeSnapshot,
    ) -> None:
        fits = not violations(believed_state(task.snapshot), [step])
        decision = recover(
            step.action,
            step.args,
            outcome,
            attempt,
            fits=fits,
            looked_for=task.looked_for,
            before=before,
            label=self._labels(task),
        )
        if decision.next is Next.RETRY:
            return  # the next turn of the loop tries the same step again
        if decision.next is Next.GIVE_UP:
            raise _End(self._end(task, OutcomeStatus.FAILED, decision.reason))
        if decision.missed is not None:  # they moved: search as for someone never seen
            task.looked_for.setdefault(decision.missed.person, []).append(decision.missed.place)
        if decision.door is not None:  # a door it could not pass: go round it, remember it
            task.avoided.add(decision.door)
        task.snapshot = record_failure(
            self.kb,
            before,
            task.snapshot,
            self.clock(),
            missed=decision.missed,
            door=decision.door,
        )
        if decision.missed is not None:  # a search going on: one line, and where next
            self._plan(task, reason=outcome.reason, searching=True)
            return
        self._plan(task, reason=decision.reason)

    def _robot_gone(self, task: Task, ref: ev.StepRef, outcome: SkillOutcome) -> Outcome:
        """The robot cannot go on (its simulator stopped): end now, nothing retried."""
        snapshot = task.snapshot
        reason = gone_reason(ref.text, outcome.reason)
        reason = ending(reason, snapshot, task.searched, stuck_text(snapshot))
        self._emit(ev.GoalFailed(reason))
        return Outcome(OutcomeStatus.FAILED, reason)

    def _cut_off(self, ref: ev.StepRef, outcome: SkillOutcome) -> Outcome:
        if outcome.status is SkillStatus.STOPPED or self._stop.is_set():
            self._emit(ev.Stopped("stopped by the user"))
            return Outcome(OutcomeStatus.STOPPED, "stopped by the user")
        reason = f"the robot stopped answering while trying to {ref.text}: {outcome.reason}"
        self._emit(ev.Stopped(reason))
        return Outcome(OutcomeStatus.TIMEOUT, reason)

    # -- opportunities ------------------------------------------------------------------

    def _look_for_chances(self, task: Task, new_things: tuple[str, ...]) -> None:
        snapshot = task.snapshot
        chance = first_chance(task, snapshot, new_things)
        if chance is None:
            return
        weighed = weigh(chance, task, snapshot, self._solve)
        self._emit(ev.Opportunity(chance.thing, chance.key, chance.instead_of, weighed.better))
        if weighed.better:
            self._adopt(task, weighed.problem, weighed.result)
            task.replans += 1
            label = self._labels(task)
            self._emit(ev.Replanned(weighed.reason(label), task.refs(label), weighed.seconds))

    # -- reporting ----------------------------------------------------------------------

    def _go_to_speaker(self, task: Task) -> str | None:
        """Go back to the person speaking to report; return why not, None if there."""
        steps, why_not = way_back(task.snapshot, self.planner)
        label = self._labels(task)
        for index, step in enumerate(steps):
            if self._stop.is_set():
                return STOPPED_ON_THE_WAY
            ref = ev.StepRef(
                index, step.action, step.args, step_text(step.action, step.args, label)
            )
            self._emit(ev.StepStarted(ref))
            before = task.snapshot
            outcome = self._execute(task, step, before)
            task.steps_taken += 1
            self._record(task, ref, step, outcome, before)
            if not outcome.ok:
                said = "" if outcome.status is SkillStatus.LOST else outcome.reason  # said once
                self._emit(ev.StepFailed(ref, outcome.status.value, said))
                return not_back_text(task.snapshot, outcome.reason)
            self._emit(ev.StepDone(ref, outcome.duration_s))
        return why_not

    def _report_conflicts(
        self, task: Task, found: Sequence[Violation], said: bool = True
    ) -> str:
        """Emit a Conflict per step that no longer fits; return the reason to replan.

        Not ``said``: the new plan says it (a search going on), the conflicts only
        record it."""
        conflicts = conflicts_of(task, found, self._labels(task))
        for conflict in conflicts:
            self._emit(conflict if said else dataclasses.replace(conflict, reason=""))
        return conflicts[0].reason

    def _update_now(self, task: Task) -> None:
        now = now_of(task, task.snapshot)
        with self._lock:
            self._now = now

    def _forget_task(self, task: Task) -> None:
        """Drop what this task assumed and never saw; the beliefs stay for the next one."""
        try:
            forget(self.kb, task.assumed, task.minted)
        except KnowledgeBaseError as error:
            log.warning("could not tidy up the task's assumptions: %s", error)

    def _labels(self, task: Task) -> Labels:
        return Labels(task.snapshot)

    def _emit(self, event: ev.ExecutiveEvent) -> None:
        for listener in self.listeners:
            try:
                listener(event)
            except Exception:  # a broken display must not stop the robot
                log.exception("an event listener failed on %s", event.kind)
