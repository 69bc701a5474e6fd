"""The roles of fact arguments: which must be known entities, which name a gripper.

The rest are attribute values (colours, sizes, genders) that need only be valid ids.
"""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

from kb.facts import PREDICATES, Pred

ENTITY_ARGS: Mapping[Pred, tuple[int, ...]] = MappingProxyType(
    {p: info.entities for p, info in PREDICATES.items()}
)
GRIPPER_ARG: Mapping[Pred, int] = MappingProxyType({Pred.IN_HAND: 1, Pred.EMPTY: 0})
