"""From plan steps to robot steps and back: object refs, renaming, the watchdog.

A plan may use instances that exist only in its problem (Algorithm 1 mints
``coke_a1``); when the executive adopts the plan it registers them in the KB as assumed
entities and renames the steps to the KB's ids. A robot step carries an ObjectRef for
every object argument, so perception knows what to look for. ``execute_with_watchdog``
runs a skill on its own thread and cuts it off if the robot stops answering;
``plan_to_speaker`` is the way back to report a failure.
"""

from __future__ import annotations

import dataclasses
import threading
import time
from collections.abc import Mapping

from asp.actions import Assumed, Atom
from asp.goals import GoalError, make_goal
from asp.initial_state import build_problem
from asp.planner import Planner
from asp.result import PlanStep
from kb.facts import Fact, FactArg, Pred
from kb.frames import SPEAKER, Action, Frame
from kb.observations import perception_label
from kb.robot import ObjectRef, Robot, SkillOutcome, SkillStatus, Step
from kb.snapshot import KnowledgeSnapshot

POLL_S = 0.05
"""How often the watchdog checks for a stop request while a skill runs."""

STOP_GRACE_S = 2.0
"""How long a robot told to stop after a hang gets before it is given up on."""


def rename_atom(atom: Atom, names: Mapping[str, str]) -> Atom:
    """Return ``atom`` with every id in ``names`` replaced by its new name."""
    if isinstance(atom, Assumed):
        fact = rename_atom(atom.fact, names)
        assert isinstance(fact, Fact)
        return Assumed(fact)
    args: tuple[FactArg, ...] = tuple(
        names.get(a, a) if isinstance(a, str) else a for a in atom.args
    )
    return Fact(atom.pred, args)


def _rename_all(atoms: frozenset[Atom], names: Mapping[str, str]) -> frozenset[Atom]:
    return frozenset(rename_atom(a, names) for a in atoms)


def rename_step(step: PlanStep, names: Mapping[str, str]) -> PlanStep:
    """Return ``step`` about the renamed ids (the same step when ``names`` is empty)."""
    if not names:
        return step
    return dataclasses.replace(
        step,
        args=tuple(names.get(a, a) for a in step.args),
        preconditions=_rename_all(step.preconditions, names),
        absent=_rename_all(step.absent, names),
        add=_rename_all(step.add, names),
        delete=_rename_all(step.delete, names),
        expected_state_after=_rename_all(step.expected_state_after, names),
    )


def object_ref(
    thing: str, snapshot: KnowledgeSnapshot, wanted: Mapping[Pred, str] | None = None
) -> ObjectRef | None:
    """Return how perception recognises object ``thing``, or None if it is no object.

    Size and colour go in only where the task asks for them (``wanted``): what
    perception once reported of them may be off, and a similar object of the wanted
    kind is as good as another.
    """
    entity = snapshot.entities.get(thing)
    if entity is None or not snapshot.types.is_a(entity.type, "object"):
        return None
    wanted = wanted or {}
    return ObjectRef(
        thing,
        perception_label(entity),
        wanted.get(Pred.SIZE),
        wanted.get(Pred.COLOUR),
        wanted.get(Pred.OWNER),
    )


def robot_step(
    step: PlanStep,
    snapshot: KnowledgeSnapshot,
    wanted: Mapping[str, Mapping[Pred, str]] | None = None,
) -> Step:
    """Return the robot's Step for a plan step, with refs for its object arguments.

    ``wanted`` maps object ids to the constraints the task puts on them.
    """
    wanted = wanted or {}
    refs = tuple(
        r for r in (object_ref(a, snapshot, wanted.get(a)) for a in step.args) if r is not None
    )
    return Step(step.action, step.args, refs)


def execute_with_watchdog(
    robot: Robot,
    step: Step,
    timeout_s: float,
    grace_s: float,
    stop: threading.Event | None = None,
) -> SkillOutcome:
    """Return the robot's outcome, or TIMEOUT if it does not answer within the limits.

    The robot gets ``timeout_s`` (its own limit) plus ``grace_s``; then it is told to
    stop and gets STOP_GRACE_S more. A skill that still hangs is abandoned on its
    daemon thread. While ``stop`` is set the robot is told to stop again and again (a
    stop that came just before the skill started is not lost). An exception from the
    robot is a FAILED outcome naming it.
    """
    box: dict[str, SkillOutcome | BaseException] = {}

    def work() -> None:
        try:
            box["outcome"] = robot.execute(step, timeout_s)
        except Exception as error:  # the robot's fault, reported, not raised
            box["outcome"] = error

    worker = threading.Thread(target=work, name=f"skill-{step.action}", daemon=True)
    worker.start()
    deadline = time.monotonic() + timeout_s + grace_s
    while worker.is_alive() and time.monotonic() < deadline:
        if stop is not None and stop.is_set():
            robot.stop()
        worker.join(min(POLL_S, max(0.0, deadline - time.monotonic())))
    if worker.is_alive():
        robot.stop()
        worker.join(STOP_GRACE_S)
        late = box.get("outcome")
        return SkillOutcome(
            step,
            SkillStatus.TIMEOUT,
            f"the robot did not finish within {timeout_s + grace_s:g} s and was cut off",
            observations=late.observations if isinstance(late, SkillOutcome) else (),
        )
    result = box.get("outcome")
    if isinstance(result, SkillOutcome):
        return result
    return SkillOutcome(step, SkillStatus.FAILED, f"the robot reported an error: {result}")


def plan_to_speaker(snapshot: KnowledgeSnapshot, planner: Planner) -> tuple[PlanStep, ...]:
    """Return the steps back to the person speaking (none if unknown or unreachable)."""
    if snapshot.speaker is None:
        return ()
    try:
        goal = make_goal([Frame(Action.MOVE, goal=SPEAKER)], snapshot)
    except GoalError:
        return ()
    return planner.plan(build_problem(goal, snapshot)).steps
