"""The roles of fact arguments: which must be known entities, which name a gripper.

The rest are attribute values (colours, sizes, genders) that need only be valid ids.
"""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

from kb.facts import Pred

ENTITY_ARGS: Mapping[Pred, tuple[int, ...]] = MappingProxyType(
    {
        Pred.IN_ROOM: (0, 1),
        Pred.IS_NEAR: (0, 1),
        Pred.IS_PLACED: (0, 1),
        Pred.IS_HELD: (0, 1),
        Pred.IN_HAND: (0,),
        Pred.EMPTY: (),
        Pred.DOOR: (0, 1, 2),
        Pred.OPEN: (0,),
        Pred.GRASPABLE: (0,),
        Pred.PLACEMENT: (0,),
        Pred.COLOUR: (0,),
        Pred.SIZE: (0,),
        Pred.OWNER: (0, 1),
        Pred.GENDER: (0,),
        Pred.BLOCKED: (0,),
    }
)
GRIPPER_ARG: Mapping[Pred, int] = MappingProxyType({Pred.IN_HAND: 1, Pred.EMPTY: 0})
