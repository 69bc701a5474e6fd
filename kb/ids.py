"""Minting KB ids from untrusted text: whatever a hint says, the id is safe."""

from __future__ import annotations

import re

from kb.facts import check_id

MAX_BASE = 48
"""Longest base kept, leaving room for ``_N`` within the 64 characters of an id."""


def sanitise(text: str) -> str:
    """Return ``text`` as id characters: lower case, runs of others as ``_``; may be ''."""
    cleaned = re.sub(r"[^a-z0-9]+", "_", text.lower())
    cleaned = re.sub(r"^[^a-z]+", "", cleaned)  # an id starts with a letter
    return cleaned[:MAX_BASE].strip("_")


def mint_base(hint: str | None, type_name: str) -> str:
    """Return the stem of a new id: the sanitised hint, or the type if nothing is left."""
    base = sanitise(hint) if hint else ""
    return check_id(base or sanitise(type_name) or "thing")
