"""From plan steps to robot steps and back: object refs, renaming, the watchdog.

A plan may use instances that exist only in its problem (Algorithm 1 mints
``coke_a1``); when the executive adopts the plan it registers them in the KB as assumed
entities and renames the steps to the KB's ids. A robot step carries an ObjectRef for
every object argument, so perception knows what to look for. ``execute_with_watchdog``
runs a skill on its own thread and cuts it off if the robot stops answering.
"""

from __future__ import annotations

import dataclasses
import threading
from collections.abc import Mapping

from asp.actions import Assumed, Atom
from asp.observations import perception_label
from asp.result import PlanStep
from kb.facts import Fact, FactArg, Pred
from kb.robot import ObjectRef, Robot, SkillOutcome, SkillStatus, Step
from kb.snapshot import KnowledgeSnapshot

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


def object_ref(thing: str, snapshot: KnowledgeSnapshot) -> ObjectRef | None:
    """Return how perception recognises object ``thing``, or None if it is no object."""
    entity = snapshot.entities.get(thing)
    if entity is None or not snapshot.types.is_a(entity.type, "object"):
        return None
    facts = snapshot.believed_facts() | snapshot.assumed_facts()

    def value(pred: Pred) -> str | None:
        found = sorted(str(f.args[1]) for f in facts if f.pred is pred and f.args[0] == thing)
        return found[0] if found else None

    return ObjectRef(thing, perception_label(entity), value(Pred.SIZE), value(Pred.COLOUR))


def robot_step(step: PlanStep, snapshot: KnowledgeSnapshot) -> Step:
    """Return the robot's Step for a plan step, with refs for its object arguments."""
    refs = tuple(r for r in (object_ref(a, snapshot) for a in step.args) if r is not None)
    return Step(step.action, step.args, refs)


def objects_of(step: PlanStep, snapshot: KnowledgeSnapshot) -> tuple[str, ...]:
    """Return the arguments of ``step`` that are objects in the KB."""
    return tuple(a for a in step.args if a in snapshot.entities and snapshot.is_a(a, "object"))


def execute_with_watchdog(
    robot: Robot, step: Step, timeout_s: float, grace_s: float
) -> SkillOutcome:
    """Return the robot's outcome, or TIMEOUT if it does not answer within the limits.

    The robot gets ``timeout_s`` (its own limit) plus ``grace_s``; then it is told to
    stop and gets STOP_GRACE_S more. A skill that still hangs is abandoned on its
    daemon thread. An exception from the robot is a FAILED outcome naming it.
    """
    box: dict[str, SkillOutcome | BaseException] = {}

    def work() -> None:
        try:
            box["outcome"] = robot.execute(step, timeout_s)
        except Exception as error:  # the robot's fault, reported, not raised
            box["outcome"] = error

    worker = threading.Thread(target=work, name=f"skill-{step.action}", daemon=True)
    worker.start()
    worker.join(timeout_s + grace_s)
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
