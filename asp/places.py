"""Control knowledge: where things usually are, to order the places worth a look.

When the robot must assume where an object is ("a coke from the kitchen", or nothing
said at all), it tries places one at a time: the kinds of furniture where such things
usually are first, then the nearest (fewest doors from the robot), never a place
already searched in this task (paper section VI: one assumption per place per task).
"""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

from asp.view import KnowledgeView
from kb.frames import ROBOT

USUAL_PLACES: Mapping[str, tuple[str, ...]] = MappingProxyType(
    {
        # Scenario 1: a coke "in the kitchen" is looked for on the table, then in the
        # cupboard; scenario 3 goes from the kitchen table on to the dining table.
        "drink": ("table", "cupboard", "fridge", "counter"),
        "food": ("counter", "fridge", "table", "cupboard"),
        "container": ("table", "cupboard", "counter"),
        "book": ("bookshelf", "desk", "nightstand", "table"),
        "remote": ("sofa", "table"),
        "object": ("table", "counter", "desk", "shelf"),
    }
)
"""Furniture types in order of preference for objects of a type (and its sub-types)."""

USUAL_PLACES_OF_PEOPLE = ("sofa", "chair", "bed", "desk", "table")


def preference(view: KnowledgeView, type_name: str) -> tuple[str, ...]:
    """Return the usual furniture types for ``type_name``, from its nearest ancestor."""
    for ancestor in view.snapshot.types.ancestors(type_name):
        if ancestor in USUAL_PLACES:
            return USUAL_PLACES[ancestor]
        if ancestor == "human":
            return USUAL_PLACES_OF_PEOPLE
    return ()


def likely_places(
    view: KnowledgeView, type_name: str, room: str | None = None, people: bool = False
) -> tuple[str, ...]:
    """Return the furniture worth a look for a ``type_name``, best first.

    Only furniture in ``room`` when one is given; only placements, unless ``people``
    (a person can be near a wardrobe); never a place in ``searched``. Usual kinds come
    first in their order, then the rest; ties go to the nearest room, then the id.
    """
    usual = preference(view, type_name)
    distance = view.room_distances(view.room_of(ROBOT))
    far = len(distance) + 1
    candidates = view.in_room(room) if room is not None else view.furniture()

    def rank(furniture: str) -> tuple[int, int, str]:
        kinds = [i for i, kind in enumerate(usual) if view.is_a(furniture, kind)]
        kind_rank = kinds[0] if kinds else len(usual)
        room_of = view.room_of(furniture)
        return kind_rank, distance.get(room_of, far) if room_of else far, furniture

    return tuple(
        sorted(
            (
                f
                for f in candidates
                if f not in view.snapshot.searched
                and view.room_of(f) is not None
                and (people or view.is_placement(f))
            ),
            key=rank,
        )
    )
