"""Planning ahead for a search that finds nothing, while the robot looks (issue 14).

A replan costs clingo one fresh Control: parsing the domain, grounding the house and
the horizons, solving; 100-200 ms on the default house, most of it the same every time
and none of it avoidable inside one call. But the replan a search needs is known
before it is needed: while findObj(coke_a1, cupboard) runs (a second or more of the
robot looking), the likeliest outcome is "no coke on the cupboard", and the KB after
it is the KB now with the cupboard searched and the assumed coke forgotten. So a spare
planner plans for that KB in a thread while the robot looks.

Nothing is taken on trust: when the replan comes, the executive builds its problem
from the KB as it really is and uses the plan made ahead only if that problem is equal
to the one planned for (the planner is deterministic, so the plan is the one it would
make now, of the same length). Anything else that happened (the coke found, a thing
seen on the way, a hint from the person) makes the problems differ, and the replan is
made as ever.
"""

from __future__ import annotations

import dataclasses
import threading
from collections.abc import Callable, Sequence
from types import MappingProxyType

from asp.actions import Assumed, fact_of
from asp.initial_state import Problem
from asp.planner import Planner
from asp.result import PlanResult, PlanStep
from kb.facts import Fact, Pred
from kb.snapshot import Belief, KnowledgeSnapshot

WAIT_S = 2.0
"""The longest a replan waits for the plan made ahead to finish (it only has less of
the same work left to do than a replan started afresh)."""


def after_a_miss(snapshot: KnowledgeSnapshot, thing: str, place: str) -> KnowledgeSnapshot:
    """Return the KB as a findObj of ``thing`` at ``place`` that finds nothing leaves it
    (asp/run/bookkeeping.give_up_place): the place searched, the assumption that the
    thing is there dropped, and a thing only assumed to exist forgotten."""
    there = Fact(Pred.IS_PLACED, (thing, place))
    entity = snapshot.entities.get(thing)
    forget = entity is not None and entity.assumed

    def kept(fact: Fact) -> bool:
        return not (forget and thing in map(str, fact.args))

    return dataclasses.replace(
        snapshot,
        entities=MappingProxyType(
            {k: e for k, e in snapshot.entities.items() if not (forget and k == thing)}
        ),
        beliefs=frozenset(b for b in snapshot.beliefs if kept(b.fact)),
        assumptions=frozenset(a for a in snapshot.assumptions if a.fact != there and kept(a.fact)),
        searched=snapshot.searched | {place},
    )


def after_the_search(
    steps: Sequence[PlanStep], snapshot: KnowledgeSnapshot
) -> KnowledgeSnapshot | None:
    """Return the KB as the search ``steps[0]`` begins leaves it if it finds nothing.

    A search begins with findObj(thing, place), or with the move before it: the robot
    sees the place as it arrives (moveTo), or every place in the room it enters
    (moveIn), and a thing assumed there and not seen is a miss found on arrival. None:
    the step begins no search for an assumed thing.
    """
    if not steps:
        return None
    first = steps[0]
    if first.action == "findObj":
        seen: tuple[str, ...] = first.args[1:2]
    elif first.action == "moveTo":
        seen = first.args[:1]
    elif first.action == "moveIn":
        seen = _furniture_in(snapshot, first.args[0]) if first.args else ()
    else:
        return None
    assumed = snapshot.assumed_facts()
    misses = [
        (str(f.args[0]), str(f.args[1]))
        for f in sorted(assumed, key=str)
        if f.pred is Pred.IS_PLACED and f.args[1] in seen
    ]
    sought = {s.args[:2] for s in steps if s.action == "findObj"}
    if not any(miss in sought for miss in misses):
        return None
    if first.action != "findObj":
        snapshot = _moved(snapshot, first)
    for thing, place in misses:
        snapshot = after_a_miss(snapshot, thing, place)
    return dataclasses.replace(snapshot, searched=snapshot.searched | set(seen))


def _furniture_in(snapshot: KnowledgeSnapshot, room: str) -> tuple[str, ...]:
    return tuple(
        sorted(
            str(f.args[0])
            for f in snapshot.believed_facts()
            if f.pred is Pred.IN_ROOM
            and f.args[1] == room
            and snapshot.is_a(str(f.args[0]), "furniture")
        )
    )


def _moved(snapshot: KnowledgeSnapshot, step: PlanStep) -> KnowledgeSnapshot:
    """Return the KB with the robot's own move done (bookkeeping.believe_effects)."""
    gone = {a for a in step.delete if isinstance(a, Fact)}
    dropped = {fact_of(a) for a in step.delete if isinstance(a, Assumed)}
    added = [Belief(a, 0.0) for a in step.add if isinstance(a, Fact)]
    return dataclasses.replace(
        snapshot,
        beliefs=frozenset(b for b in snapshot.beliefs if b.fact not in gone) | set(added),
        assumptions=frozenset(a for a in snapshot.assumptions if a.fact not in dropped),
    )


@dataclasses.dataclass
class _Ahead:
    problem: Problem
    thread: threading.Thread | None = None
    result: PlanResult | None = None

    def running(self) -> bool:
        return self.thread is not None and self.thread.is_alive()


class Foresight:
    """One plan made ahead at a time, on a planner of its own."""

    def __init__(self, planner: Planner) -> None:
        self.planner = planner
        self._ahead: _Ahead | None = None
        self.hits = 0
        """Replans that used the plan made ahead (for benchmarks)."""
        self.misses = 0
        """Replans after a plan made ahead whose problem turned out different."""

    def look_ahead(
        self,
        steps: Sequence[PlanStep],
        snapshot: KnowledgeSnapshot,
        problem_for: Callable[[KnowledgeSnapshot], Problem],
    ) -> None:
        """Start planning for the search ``steps[0]`` begins finding nothing, if it
        begins one; ``problem_for`` builds the replan's problem from a KB."""
        self.drop()
        predicted = after_the_search(steps, snapshot)
        if predicted is None:
            return
        try:
            problem = problem_for(predicted)
        except ValueError:  # no problem to plan (a goal that needs nothing more)
            return
        ahead = _Ahead(problem)
        ahead.thread = threading.Thread(
            target=self._plan, args=(ahead,), name="semplan-foresight", daemon=True
        )
        self._ahead = ahead
        ahead.thread.start()

    def _plan(self, ahead: _Ahead) -> None:
        try:
            ahead.result = self.planner.plan(ahead.problem)
        except Exception:  # a plan made ahead is only a guess: the replan makes its own
            ahead.result = None

    def take(self, problem: Problem) -> PlanResult | None:
        """Return the plan made ahead if it was made for ``problem``, else None."""
        ahead, self._ahead = self._ahead, None
        if ahead is None:
            return None
        if ahead.problem != problem:
            self.misses += 1
            self._stop(ahead)
            return None
        if ahead.thread is not None:
            ahead.thread.join(WAIT_S)
        result = ahead.result
        whole = result is not None and not result.stats.interrupted and result.stats.optimal
        if ahead.running() or result is None or not result.solved or not whole:
            # cut short or still running: a replan of its own decides, with its full time
            self._stop(ahead)
            return None
        self.hits += 1
        return result

    def drop(self) -> None:
        """Forget the plan made ahead (a new step, a stop, the task's end)."""
        ahead, self._ahead = self._ahead, None
        if ahead is not None:
            self._stop(ahead)

    def _stop(self, ahead: _Ahead) -> None:
        # again and again: an interrupt before the search has started is lost
        while ahead.running() and ahead.thread is not None:
            self.planner.interrupt()
            ahead.thread.join(0.05)
