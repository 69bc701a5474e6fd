"""What the dialogue manager answers: a Reply and its kind."""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

from asp.goals import Goal
from asp.result import PlanResult
from chatbot.nlu.wording import Clarify
from kb.frames import Frame


class ReplyKind(StrEnum):
    """What a reply is for the caller."""

    PLAN = "plan"
    """The frames were planned: ``plan`` is what the robot would run."""
    QUESTION = "question"
    """The robot asks; the next line answers ``question``."""
    ACK = "ack"
    """Knowledge taken, a "don't" noted, or nothing to do."""
    CANCELLED = "cancelled"
    """The task being discussed was dropped."""
    CANNOT = "cannot"
    """The robot cannot help with this; ``text`` says why."""
    EXPLAIN = "explain"
    """The user asks why or what the robot is doing: the caller explains (/why)."""


@dataclass(frozen=True)
class Reply:
    text: str
    kind: ReplyKind
    question: Clarify | None = None
    choices: tuple[str, ...] = ()
    """Entity ids to choose from, for a "which" question."""
    frames: tuple[Frame, ...] = ()
    plan: PlanResult | None = None
    goal: Goal | None = None
    """The goal the plan reaches, built once: the robot runs this goal, not the frames
    again (where the frames it runs are the frames planned)."""
    unread: tuple[str, ...] = ()
    """Words of the line no frame used, named back in ``text`` (the chat does the rest;
    a one-shot command does all or nothing)."""

    def __post_init__(self) -> None:
        if (self.kind is ReplyKind.QUESTION) != (self.question is not None):
            raise ValueError("a question reply, and only it, carries a question")
        if (self.kind is ReplyKind.PLAN) != (self.plan is not None):
            raise ValueError("a plan reply, and only it, carries a plan")
