"""The executive: plan, execute, monitor, replan (paper section VI-B).

The loop below is the paper's: plan from what the KB holds; then, until the goal holds,
read the KB afresh, check the rest of the plan against it (monitor) and replan where
it no longer fits, else execute the next step. Its parts live beside it:

- planning.py: plan and replan (Algorithm 1 assumes what is not known yet);
- stepping.py and acting.py: execute one step, fold what was seen into the KB, and
  recover from a failed step (retry once, go round, search anew, or give up);
- monitoring.py: conflicts with the rest of the plan, the goal met, opportunities;
- ending.py: every ending that is not success goes back to the speaker and says why,
  where the robot looked and what it holds.

Events go to the listeners passed in; ``request_stop`` and ``explain`` may be called
from any thread while ``run`` works.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable, Sequence

from asp.goals import Goal, GoalError, make_goal
from asp.planner import Planner
from asp.run import events as ev
from asp.run.bookkeeping import forget, start_task
from asp.run.context import Crew, End
from asp.run.ending import end
from asp.run.foresight import Foresight
from asp.run.monitor import already_done
from asp.run.monitoring import done_text, goal_reached, met_already, plan_still_fits
from asp.run.obstacles import blocked_doors
from asp.run.planning import plan
from asp.run.report import explain_step
from asp.run.stepping import do_step
from asp.run.task import Limits, Task
from kb.frames import Frame
from kb.robot import Robot
from kb.store import KnowledgeBase, KnowledgeBaseError

PLAN_WAIT_S = 3.0
"""How long "why?" waits for the plan being made to give a step to explain."""

log = logging.getLogger(__name__)

OutcomeStatus = ev.OutcomeStatus
Outcome = ev.Outcome

__all__ = ["Executive", "Limits", "Outcome", "OutcomeStatus"]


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
        self.crew = Crew(
            kb,
            robot,
            planner,
            list(listeners),
            limits or Limits(),
            clock,
            Foresight(foresight) if foresight is not None else None,
        )
        self.age = age
        """Whether object sightings of earlier tasks become assumptions at a task's start."""
        self._running = threading.Lock()

    @property
    def listeners(self) -> list[ev.Listener]:
        """The listeners events go to; one may be added between tasks."""
        return self.crew.listeners

    @property
    def foresight(self) -> Foresight | None:
        return self.crew.foresight

    @property
    def last_planning_s(self) -> list[float]:
        """Time of every (re)planning call of the last task, for benchmarks."""
        return self.crew.planning_s

    # -- from any thread ------------------------------------------------------------

    def request_stop(self) -> None:
        """Stop the task at the next step boundary, interrupting the running skill."""
        crew = self.crew
        crew.stop.set()
        crew.planner.interrupt()
        if crew.foresight is not None:
            crew.foresight.planner.interrupt()
        crew.robot.stop()

    def explain(self, wait_s: float = PLAN_WAIT_S) -> str:
        """Return the current step, the goal it serves and the assumptions it rests on.

        While a plan is being made this waits up to ``wait_s`` for its first step.
        """
        now = self.crew.next_step_known(wait_s)
        if now.working and not now.goal:
            return "I am working out what the task asks of me."
        return explain_step(now.step, now.position, now.goal, now.assumptions)

    def expect_task(self) -> None:
        """Say a task is about to be run from another thread: until it ends, "why?"
        waits for its plan instead of answering that the robot is idle."""
        self.crew.expect_task()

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
            self.crew.update_now(None)  # idle, also after a goal that could not be made
            self._running.release()

    def _run_task(self, task: Goal | Sequence[Frame]) -> Outcome:
        crew = self.crew
        crew.stop.clear()
        crew.planning_s = []
        began = crew.clock()
        try:
            known = start_task(crew.kb, self.age)
            goal = task if isinstance(task, Goal) else make_goal(task, known)
        except GoalError as error:
            return Outcome(OutcomeStatus.REJECTED, str(error), candidates=error.candidates)
        except KnowledgeBaseError as error:
            return Outcome(OutcomeStatus.FAILED, f"the knowledge base failed ({error})")
        state = Task(goal=goal, deadline=began + crew.limits.task_timeout_s, snapshot=known)
        state.remembered = blocked_doors(known)
        state.excluded = already_done(goal, known)
        crew.update_now(state)  # "why?" from now on is about this goal
        try:
            outcome = self._loop(state)
        except End as ended:
            outcome = ended.outcome
        except KnowledgeBaseError as error:
            reason = f"I stopped: the knowledge base failed ({error})"
            crew.emit(ev.GoalFailed(reason))
            outcome = Outcome(OutcomeStatus.FAILED, reason)
        finally:
            self._forget_task(state)
            if crew.foresight is not None:
                crew.foresight.drop()
        return state.costed(outcome, crew.clock() - began)

    def _loop(self, task: Task) -> Outcome:
        """Plan, then monitor, execute and replan until the goal holds (or the task ends)."""
        crew = self.crew
        if goal_reached(task):  # "the red book" Mary has already: nothing to do
            reason = f"done: {met_already(task)}; there was nothing to do"
            return end(crew, task, OutcomeStatus.REACHED, reason)
        plan(crew, task, reason=None)
        while True:
            self._check_limits(task)
            # The one read of the KB that is not after a write of the executive's own:
            # the person may have told it something from the chat's thread meanwhile
            # (a hint where to look, mid-task), so each turn of the loop reads it afresh.
            task.snapshot = crew.kb.snapshot()
            if not task.steps:
                if goal_reached(task):
                    return end(crew, task, OutcomeStatus.REACHED, done_text(task))
                plan(crew, task, reason="the plan is done but the goal does not hold yet")
                continue
            if plan_still_fits(crew, task):  # else it replanned
                do_step(crew, task)

    def _check_limits(self, task: Task) -> None:
        crew = self.crew
        if crew.stop.is_set():
            raise End(crew.stopped())
        if crew.clock() > task.deadline:
            limit = crew.limits.task_timeout_s
            reason = f"I ran out of time ({limit:g} s) before {task.goal_words}"
            raise End(end(crew, task, OutcomeStatus.TIMEOUT, reason))

    def _forget_task(self, task: Task) -> None:
        """Drop what this task assumed and never saw; the beliefs stay for the next one."""
        try:
            forget(self.crew.kb, task.assumed, task.minted)
        except KnowledgeBaseError as error:
            log.warning("could not tidy up the task's assumptions: %s", error)
