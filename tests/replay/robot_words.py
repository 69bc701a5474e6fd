"""What must never be in a robot line: the KB's and the planner's own names."""

from __future__ import annotations

import re

INTERNAL = (
    re.compile(r"\b[a-z][a-z0-9]*_[a-z0-9_]+\b"),  # ids: guest_bed, lisa_1, door_study_kitchen
    re.compile(r"\b[a-z]+[0-9]+\b"),  # ids with their number glued on: book1
    re.compile(r"\b[a-z]+[A-Z][A-Za-z]*\("),  # atoms: moveIn(, isPlaced(
    re.compile(r"\([a-z][a-z0-9_]*(?:, ?[a-z][a-z0-9_]*)+\)"),  # an atom's args: (cup, desk)
)


def internal_names(lines: list[str]) -> list[str]:
    """Return each robot line that shows an internal name, with the name."""
    return [
        f"{found.group()!r} in {line!r}"
        for line in lines
        for pattern in INTERNAL
        if (found := pattern.search(line))
    ]
