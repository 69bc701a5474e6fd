"""Kinds of things the robot learns from people: the open world has more than it knows.

"Bring me a pen" in a house whose robot has never heard of pens: the pen is a thing
(an object), one the robot must look for like any object it has not seen. The KB keeps
each kind it learns in its ``kinds`` meta row ("pen:object,towel:object"), so the kind
is still known, and its things still valid, when the KB is opened again.
"""

from __future__ import annotations

from collections.abc import Mapping

from kb.facts import FactError, check_id

META_KEY = "kinds"
NEW_KIND_PARENT = "object"
"""What a kind a person names is taken to be: a thing the robot may fetch."""


class KindsError(ValueError):
    """A kinds row the store could not have written."""


def parse_kinds(text: str | None) -> dict[str, str]:
    """Return {kind: parent} of a kinds meta row; KindsError for a malformed one."""
    kinds: dict[str, str] = {}
    for entry in (text or "").split(","):
        if not entry:
            continue
        kind, sep, parent = entry.partition(":")
        try:
            check_id(kind)
            check_id(parent)
        except FactError as error:
            raise KindsError(f"holds {entry!r}, not kind:parent ({error})") from None
        if not sep:
            raise KindsError(f"holds {entry!r}, not kind:parent")
        kinds[kind] = parent
    return kinds


def kinds_text(kinds: Mapping[str, str]) -> str:
    """Return the kinds meta row of {kind: parent}, sorted (the same kinds, the same row)."""
    return ",".join(f"{kind}:{parent}" for kind, parent in sorted(kinds.items()))
