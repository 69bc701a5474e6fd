"""A knowledge snapshot for people: a listing grouped by entity, and a JSON form.

Beliefs are marked ``seen`` with the time, assumptions ``assumed`` with their source.
A fact is listed under its first argument, so ``empty(hand)`` comes under the gripper.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from kb.facts import Fact
from kb.history import HistoryEntry
from kb.snapshot import Assumption, Belief, KnowledgeSnapshot

_OTHER = "other facts"


def describe(
    snapshot: KnowledgeSnapshot,
    history: Iterable[HistoryEntry] = (),
    grippers: Iterable[str] = (),
) -> str:
    """Return the knowledge as text; an entity with no facts is still listed."""
    grouped = _group(snapshot)
    lines = [f"Speaker: {snapshot.speaker or 'unknown'}"]
    searched = ", ".join(sorted(snapshot.searched)) or "none"
    lines.append(f"Searched in this task: {searched}")
    for entity in snapshot.entities.values():
        marker = ", assumed to exist" if entity.assumed else ""
        name = f" {entity.name!r}" if entity.name else ""
        lines.append(f"{entity.id}{name} ({entity.type}{marker})")
        lines.extend(grouped.pop(entity.id, []))
    gripper_ids = set(grippers)
    for subject, facts in grouped.items():
        lines.append(f"{subject} ({'gripper' if subject in gripper_ids else _OTHER})")
        lines.extend(facts)
    recent = [str(entry) for entry in history]
    if recent:
        lines.append("Recent changes:")
        lines.extend(f"  {entry}" for entry in recent)
    return "\n".join(lines)


def _group(snapshot: KnowledgeSnapshot) -> dict[str, list[str]]:
    """Return listing lines per subject: beliefs first, then assumptions, each sorted."""
    grouped: dict[str, list[str]] = {}
    for belief in sorted(snapshot.beliefs, key=lambda b: b.fact):
        grouped.setdefault(_subject(belief.fact), []).append(
            f"  seen     {belief.fact}  t={belief.time:g}"
        )
    for assumption in sorted(snapshot.assumptions, key=lambda a: a.fact):
        grouped.setdefault(_subject(assumption.fact), []).append(
            f"  assumed  {assumption.fact}  ({assumption.source.value})"
        )
    return grouped


def _subject(fact: Fact) -> str:
    return str(fact.args[0])


def snapshot_json(
    snapshot: KnowledgeSnapshot, history: Iterable[HistoryEntry] = ()
) -> dict[str, Any]:
    """Return the knowledge as plain JSON data (facts as text and as pred + args)."""
    return {
        "speaker": snapshot.speaker,
        "searched": sorted(snapshot.searched),
        "entities": [
            {"id": e.id, "type": e.type, "name": e.name, "assumed": e.assumed}
            for e in snapshot.entities.values()
        ],
        "beliefs": [_belief_json(b) for b in sorted(snapshot.beliefs, key=lambda b: b.fact)],
        "assumptions": [
            _assumption_json(a) for a in sorted(snapshot.assumptions, key=lambda a: a.fact)
        ],
        "history": [_history_json(h) for h in history],
    }


def _fact_json(fact: Fact) -> dict[str, Any]:
    return {"fact": str(fact), "pred": fact.pred.value, "args": list(fact.args)}


def _belief_json(belief: Belief) -> dict[str, Any]:
    return {**_fact_json(belief.fact), "time": belief.time}


def _assumption_json(assumption: Assumption) -> dict[str, Any]:
    return {
        **_fact_json(assumption.fact),
        "source": assumption.source.value,
        "time": assumption.time,
    }


def _history_json(entry: HistoryEntry) -> dict[str, Any]:
    return {
        "seq": entry.seq,
        "time": entry.time,
        "event": entry.event.value,
        "fact": None if entry.fact is None else str(entry.fact),
        "entity": entry.entity,
        "source": None if entry.source is None else entry.source.value,
        "detail": entry.detail,
    }
