"""Saving a chat session as a transcript that `semplan replay` runs (`/save FILE`)."""

from __future__ import annotations

import os
import re
from pathlib import Path
from typing import TYPE_CHECKING

import yaml

from chatbot.transcript import outcome_for

if TYPE_CHECKING:
    from chatbot.engine import TaskRecord, TurnRecord

PATTERN_CHARS = 60
"""How much of the robot's answer a saved turn insists on: enough to mean the same."""


def transcript_text(
    name: str, world: Path | None, turns: list[TurnRecord], tasks: list[TaskRecord]
) -> str:
    """Return the YAML of a transcript for these turns (expecting the same answers)."""
    document: dict[str, object] = {"name": name, "world": str(world) if world else "default"}
    saved_turns: list[dict[str, object]] = []
    for turn in turns:
        entry: dict[str, object] = {"user": turn.user}
        if turn.reply:
            entry["robot"] = "^" + re.escape(turn.reply[:PATTERN_CHARS]).replace("\\ ", " ")
        if turn.after_steps is not None:
            entry["after_steps"] = turn.after_steps
        saved_turns.append(entry)
    document["turns"] = saved_turns
    last = next((t.outcome for t in reversed(tasks) if t.outcome is not None), None)
    if last is not None:
        document["expect"] = {"outcome": outcome_for(last.status.value).value}
    return yaml.safe_dump(document, sort_keys=False, allow_unicode=True, width=100)


def save_transcript(
    path: Path, world: Path | None, turns: list[TurnRecord], tasks: list[TaskRecord]
) -> Path:
    """Write the transcript; the world is named relative to the transcript's folder."""
    path.parent.mkdir(parents=True, exist_ok=True)
    if world is not None:
        world = Path(os.path.relpath(world.resolve(), path.parent.resolve()))
    path.write_text(transcript_text(path.stem, world, turns, tasks), encoding="utf-8")
    return path
