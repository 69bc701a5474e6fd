"""The KB's audit trail: what the robot came to believe, assume or forget, and when."""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

from kb.facts import Fact
from kb.snapshot import Source


class Event(StrEnum):
    """What happened to the knowledge."""

    SEEDED = "seeded"
    """The KB was wiped and loaded from a world file (``detail`` names it)."""
    BELIEVED = "believed"
    """The robot saw a fact."""
    FORGOTTEN = "forgotten"
    """An older belief was replaced by one it conflicts with (``detail`` says which)."""
    RETRACTED = "retracted"
    """A belief (or assumption) was shown false."""
    ASSUMED = "assumed"
    """The robot was told or guessed a fact (``source`` says which)."""
    CONFIRMED = "confirmed"
    """An assumption was seen to be true and became a belief."""
    DROPPED = "dropped"
    """An assumption was contradicted or given up."""
    ENTITY_ADDED = "entity added"
    ENTITY_REMOVED = "entity removed"
    ENTITY_CONFIRMED = "entity confirmed"
    """An assumed instance was seen to exist."""
    SPEAKER = "speaker"
    """The person speaking changed (``entity``)."""


@dataclass(frozen=True)
class HistoryEntry:
    """One change to the knowledge; ``seq`` orders entries, ``time`` is the robot's clock."""

    seq: int
    time: float
    event: Event
    fact: Fact | None = None
    entity: str | None = None
    source: Source | None = None
    detail: str = ""

    def __str__(self) -> str:
        subject = str(self.fact) if self.fact is not None else (self.entity or "")
        parts = [f"t={self.time:g}", self.event.value, subject]
        if self.source is not None:
            parts.append(f"({self.source.value})")
        if self.detail:
            parts.append(f"- {self.detail}")
        return " ".join(p for p in parts if p)
