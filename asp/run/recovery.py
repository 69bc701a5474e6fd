"""What the executive does after a step failed: retry, search, go round, replan, give up.

A pure decision over the step, its outcome and the task's history (paper section VI-B
and scenario 5), so each rule reads, and is tested, on its own:

- a person not found where expected (they moved) is searched for anew, once per place;
- a door the robot could not pass is avoided for the rest of the task;
- a grasp that slipped is tried once more while the plan still fits;
- any step that failed MAX_ATTEMPTS times ends the task with the reason;
- anything else (an effect that did not happen) means a new plan.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from enum import StrEnum

from asp.run.report import Label, step_text
from asp.run.whereabouts import Missed, missed_person
from kb.robot import SkillOutcome
from kb.snapshot import KnowledgeSnapshot

MAX_ATTEMPTS = 2
"""Tries of one step before it counts as failed for good (scenario 5: grasp twice)."""


class Next(StrEnum):
    """What to do after a failed step."""

    RETRY = "retry"
    """Run the same step again (a grasp that slipped)."""
    SEARCH_PERSON = "search_person"
    """Forget where the person was thought to be and plan a search for them."""
    GO_ROUND = "go_round"
    """Avoid the door for this task and plan another way."""
    REPLAN = "replan"
    """Plan again from what is now believed."""
    GIVE_UP = "give_up"
    """End the task: the step failed too often."""


@dataclass(frozen=True)
class Recovery:
    """The decision, the words for it, and what it is about."""

    next: Next
    reason: str = ""
    missed: Missed | None = None
    door: str | None = None
    searching: bool = False
    """A look that found nothing: a search going on, said with where it looks next."""


def recover(
    action: str,
    args: tuple[str, ...],
    outcome: SkillOutcome,
    attempt: int,
    *,
    fits: bool,
    looked_for: Mapping[str, Sequence[str]],
    before: KnowledgeSnapshot,
    label: Label,
) -> Recovery:
    """Return what to do after step ``action(args)`` ended with ``outcome``.

    ``fits``: the step's preconditions still hold; ``looked_for``: person -> places
    they were already missed at in this task; ``before``: the KB before the step.
    """
    words = step_text(action, args, label)
    missed = None if outcome.ok else missed_person(action, args, before)
    if missed is not None and missed.place not in looked_for.get(missed.person, ()):
        why = f"{words} failed: {outcome.reason}; I will look for {label(missed.person)}"
        return Recovery(Next.SEARCH_PERSON, why, missed=missed)
    if action == "moveIn" and not outcome.ok and len(args) == 3:
        # the failure itself was just said ("That didn't work: the door ... is blocked")
        why = f"I can't get through {label(args[2])}, so I'm going another way"
        return Recovery(Next.GO_ROUND, why, door=args[2])
    if action == "pickup" and not outcome.ok and attempt < MAX_ATTEMPTS and fits:
        return Recovery(Next.RETRY)
    if not outcome.ok and attempt >= MAX_ATTEMPTS:
        why = outcome.reason or outcome.status.value
        return Recovery(Next.GIVE_UP, f"I could not {words}: {why} ({attempt} attempts)")
    if action == "findObj" and not outcome.ok and len(args) == 2:
        # "the remote is not on the sofa", as a look that comes to nothing reads
        return Recovery(Next.REPLAN, f"{label(args[0])} is not on {label(args[1])}", searching=True)
    why = outcome.reason or "the step did not have its expected effect"
    return Recovery(Next.REPLAN, f"{words} failed: {why}")
