"""Tiny hand-made world files for the kb tests."""

from __future__ import annotations

from pathlib import Path

# Two rooms side by side with a door between them, one table, one person, one cup.
TINY = """\
name: tiny
speaker: ann
seed: 3
house:
  rooms:
    - {id: hall, x: [0, 4], y: [0, 4]}
    - {id: den, x: [4, 8], y: [0, 4]}
  doors:
    - {id: hall_den, rooms: [hall, den], at: [4, 2], open: true}
  furniture:
    - {id: table, type: table, room: hall, at: [1, 1], size: [1, 1, 0.7]}
    - {id: shelf, type: shelf, room: den, at: [7, 1], size: [1, 0.5, 1.5]}
truth:
  robot: {room: hall, near: table}
  people:
    - {id: ann, name: Ann, gender: female, near: table}
  objects:
    - {id: cup1, type: cup, on: table, colour: red, size: small}
    - {id: coke1, type: coke, on: shelf}
knowledge:
  robot: {room: hall, near: table}
  people:
    - {id: ann, name: Ann, gender: female, room: hall}
  objects:
    - {id: cup1, type: cup, on: table, colour: red}
    - {id: coke1, type: coke}
  assumptions:
    - {fact: [isPlaced, coke1, shelf], source: told}
"""


def tiny(old: str = "", new: str = "") -> str:
    """Return the tiny world with one piece of text replaced (it must be there)."""
    if old:
        assert old in TINY, old
    return TINY.replace(old, new, 1) if old else TINY


def line_of(text: str, fragment: str) -> int:
    """Return the 1-based line of the first occurrence of ``fragment``."""
    return text[: text.index(fragment)].count("\n") + 1


def write(tmp_path: Path, text: str, name: str = "world.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path
