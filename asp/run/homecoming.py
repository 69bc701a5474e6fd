"""The end of a task that did not succeed: the way back to the speaker, and its words.

Issue 14: every ending that is not success goes back to the person (or says why it
cannot) and reports what the robot tried, where it looked and what it holds. A robot
that is gone (its simulator stopped) cannot come back: it says so, once.
"""

from __future__ import annotations

from collections.abc import Sequence

from asp.actions import ROBOT
from asp.planner import Planner
from asp.result import PlanStep
from asp.run.bookkeeping import without
from asp.run.obstacles import blocked_doors
from asp.run.report import Labels, ending_text
from asp.run.steps import plan_to_speaker
from kb.facts import Fact, Pred
from kb.snapshot import KnowledgeSnapshot

STOPPED_ON_THE_WAY = "I stopped on my way back, as you asked"


def way_back(
    snapshot: KnowledgeSnapshot, planner: Planner
) -> tuple[tuple[PlanStep, ...], str | None]:
    """Return the steps back to the speaker, or why there are none.

    No steps and no reason: the robot is there already, or nobody is speaking.
    """
    speaker = snapshot.speaker
    if speaker is None:
        return (), None
    # round the doors found blocked (in this task or before), while there is a way
    blocked = sorted(blocked_doors(snapshot))
    steps = plan_to_speaker(without(snapshot, *blocked), planner) if blocked else ()
    steps = steps or plan_to_speaker(snapshot, planner)
    there = Fact(Pred.IS_NEAR, (ROBOT, speaker)) in snapshot.believed_facts()
    if not steps and not there:
        return (), f"I could not find a way back to {Labels(snapshot)(speaker)}"
    return steps, None


def not_back_text(snapshot: KnowledgeSnapshot, why: str) -> str:
    """Return why the robot could not come back to the speaker."""
    speaker = snapshot.speaker
    who = Labels(snapshot)(speaker) if speaker is not None else "you"
    return f"I could not come back to {who}: {why}"


def held_things(snapshot: KnowledgeSnapshot) -> list[str]:
    """Return what the robot believes its grippers hold, by id."""
    return sorted(str(f.args[0]) for f in snapshot.believed_facts() if f.pred is Pred.IN_HAND)


def ending(
    reason: str, snapshot: KnowledgeSnapshot, looked: Sequence[str], back: str | None
) -> str:
    """Return the failure report: the reason, where the robot looked, what it holds."""
    return ending_text(reason, looked, held_things(snapshot), Labels(snapshot), back)


def gone_reason(step_words: str, why: str) -> str:
    """Return why a task ended because the robot itself is gone."""
    return f"I had to end the task while trying to {step_words}: {why or 'the robot stopped'}"


def stuck_text(snapshot: KnowledgeSnapshot) -> str:
    """Return why a robot that is gone does not come back to the speaker."""
    speaker = snapshot.speaker
    who = Labels(snapshot)(speaker) if speaker is not None else "you"
    return f"I cannot move until it runs again, so I cannot come back to {who}"
