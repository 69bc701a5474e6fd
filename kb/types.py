"""The type hierarchy: five top types and their sub-types (paper Fig. 2).

Types are rigid: ``coke(coke1)`` never changes, and static laws lift membership up the
tree (``drink(X) :- coke(X)``). An entity's type may be a leaf (coke) or an inner node
(drink, for "bring me a drink" when the kind is unknown).
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

from kb.facts import check_id

TOP_TYPES = ("robot", "human", "furniture", "room", "object")

# child -> parent; the top types have no entry.
DEFAULT_PARENTS: Mapping[str, str] = MappingProxyType(
    {
        "female": "human",
        "male": "human",
        # furniture, including the fixed parts of the house a robot deals with
        "table": "furniture",
        "desk": "furniture",
        "cupboard": "furniture",
        "fridge": "furniture",
        "counter": "furniture",
        "sofa": "furniture",
        "chair": "furniture",
        "bookshelf": "furniture",
        "shelf": "furniture",
        "bed": "furniture",
        "nightstand": "furniture",
        "wardrobe": "furniture",
        "door": "furniture",
        "sink": "furniture",
        "dishwasher": "furniture",
        "drawer": "furniture",
        "trash_bin": "furniture",
        # objects
        "drink": "object",
        "coke": "drink",
        "pepsi": "drink",
        "beer": "drink",
        "water": "drink",
        "juice": "drink",
        "milk": "drink",
        "wine": "drink",
        "tea": "drink",
        "coffee": "drink",
        "food": "object",
        "fruit": "food",
        "apple": "fruit",
        "orange": "fruit",
        "banana": "fruit",
        "pear": "fruit",
        "lemon": "fruit",
        "peach": "fruit",
        "plum": "fruit",
        "strawberry": "fruit",
        "grape": "fruit",
        "snack": "food",
        "chips": "snack",
        "cookie": "snack",
        "cereal": "food",
        "soup": "food",
        "sugar": "food",
        "tuna": "food",
        "container": "object",
        "cup": "container",
        "mug": "container",
        "bowl": "container",
        "plate": "container",
        # GPSR's "dishes" also count cutlery; the lexicon maps "dish" to container
        "cutlery": "object",
        "spoon": "cutlery",
        "fork": "cutlery",
        "knife": "cutlery",
        "cleaning_supply": "object",
        "soap": "cleaning_supply",
        "cleanser": "cleaning_supply",
        "book": "object",
        "remote": "object",
        "sponge": "object",
        "toy": "object",
        "ball": "toy",
    }
)


class TypeError_(ValueError):
    """An unknown type or a malformed hierarchy."""


@dataclass(frozen=True)
class TypeHierarchy:
    """A tree of type names; every name is a valid KB id."""

    parents: Mapping[str, str] = field(default_factory=lambda: DEFAULT_PARENTS)

    def __post_init__(self) -> None:
        for child, parent in self.parents.items():
            check_id(child)
            check_id(parent)
        for name in self.parents:
            self._check_reaches_top(name)

    def _check_reaches_top(self, name: str) -> None:
        seen: set[str] = set()
        while name in self.parents:
            if name in seen:
                raise TypeError_(f"type {name!r} is its own ancestor")
            seen.add(name)
            name = self.parents[name]
        if name not in TOP_TYPES:
            raise TypeError_(f"type {name!r} is not one of the top types {TOP_TYPES}")

    def with_kinds(self, kinds: Mapping[str, str]) -> TypeHierarchy:
        """Return the hierarchy with the new kinds (name -> parent) put under their parents;
        a name it has already keeps its place."""
        fresh = {k: v for k, v in kinds.items() if k not in self}
        if not fresh:
            return self
        return TypeHierarchy(MappingProxyType({**self.parents, **fresh}))

    def __contains__(self, name: object) -> bool:
        return name in self.parents or name in TOP_TYPES

    def __iter__(self) -> Iterator[str]:
        yield from TOP_TYPES
        yield from self.parents

    def parent(self, name: str) -> str | None:
        """Return the parent type, or None for a top type."""
        self.require(name)
        return self.parents.get(name)

    def ancestors(self, name: str) -> tuple[str, ...]:
        """Return the type itself and all its ancestors, nearest first."""
        self.require(name)
        chain = [name]
        while chain[-1] in self.parents:
            chain.append(self.parents[chain[-1]])
        return tuple(chain)

    def is_a(self, name: str, ancestor: str) -> bool:
        """Return True if ``name`` is ``ancestor`` or below it."""
        return ancestor in self.ancestors(name)

    def top(self, name: str) -> str:
        """Return the top type of ``name`` (robot, human, furniture, room or object)."""
        return self.ancestors(name)[-1]

    def children(self, name: str) -> tuple[str, ...]:
        """Return the direct sub-types of ``name``."""
        self.require(name)
        return tuple(child for child, parent in self.parents.items() if parent == name)

    def descendants(self, name: str) -> tuple[str, ...]:
        """Return ``name`` and every type below it."""
        return tuple(t for t in self if self.is_a(t, name))

    def static_laws(self) -> tuple[tuple[str, str], ...]:
        """Return (child, parent) pairs: parent(X) :- child(X)."""
        return tuple(sorted(self.parents.items()))

    def require(self, name: str) -> str:
        """Return ``name`` if it is a known type; raise TypeError_ otherwise."""
        if name not in self:
            raise TypeError_(f"unknown type {name!r}")
        return name
