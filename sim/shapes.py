"""What things look like in the sim: object shapes by type, size classes, named colours.

Plain data, no pybullet: the builder, perception (which measures sizes and colours
back from what it renders) and the rerun logger all read these tables.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum


class ShapeKind(StrEnum):
    BOX = "box"
    CYLINDER = "cylinder"
    SPHERE = "sphere"


@dataclass(frozen=True)
class Shape:
    """A primitive at the medium size: half extents (x, y, z) in metres."""

    kind: ShapeKind
    half_extents: tuple[float, float, float]
    mass: float = 0.3

    def __post_init__(self) -> None:
        if min(self.half_extents) <= 0:
            raise ValueError(f"shape half extents must be positive, got {self.half_extents}")

    def scaled(self, factor: float) -> Shape:
        """Return the shape grown by ``factor`` in every direction."""
        hx, hy, hz = self.half_extents
        return Shape(self.kind, (hx * factor, hy * factor, hz * factor), self.mass * factor**3)

    @property
    def radius(self) -> float:
        """Return the footprint radius: what it needs around it on a surface."""
        return max(self.half_extents[0], self.half_extents[1])


_CAN = Shape(ShapeKind.CYLINDER, (0.033, 0.033, 0.06), 0.35)
_BOTTLE = Shape(ShapeKind.CYLINDER, (0.035, 0.035, 0.11), 0.5)
_FRUIT = Shape(ShapeKind.SPHERE, (0.04, 0.04, 0.04), 0.15)

OBJECT_SHAPES: dict[str, Shape] = {
    "coke": _CAN,
    "pepsi": _CAN,
    "beer": _BOTTLE,
    "water": _BOTTLE,
    "juice": _BOTTLE,
    "milk": _BOTTLE,
    "cup": Shape(ShapeKind.CYLINDER, (0.04, 0.04, 0.05), 0.2),
    "mug": Shape(ShapeKind.CYLINDER, (0.042, 0.042, 0.05), 0.3),
    "bowl": Shape(ShapeKind.CYLINDER, (0.07, 0.07, 0.03), 0.3),
    "plate": Shape(ShapeKind.CYLINDER, (0.11, 0.11, 0.01), 0.3),
    "apple": _FRUIT,
    "orange": _FRUIT,
    "banana": Shape(ShapeKind.BOX, (0.09, 0.02, 0.02), 0.12),
    "book": Shape(ShapeKind.BOX, (0.075, 0.11, 0.02), 0.4),
    "remote": Shape(ShapeKind.BOX, (0.025, 0.085, 0.012), 0.1),
}
DEFAULT_SHAPE = Shape(ShapeKind.BOX, (0.04, 0.04, 0.04), 0.2)

SIZE_FACTORS: dict[str, float] = {"small": 0.8, "medium": 1.0, "big": 1.3}


def object_shape(type_name: str, size: str | None) -> Shape:
    """Return the shape of an object of this type and size class (medium when None)."""
    base = OBJECT_SHAPES.get(type_name, DEFAULT_SHAPE)
    factor = SIZE_FACTORS.get(size or "medium")
    if factor is None:
        raise ValueError(f"unknown size {size!r}; sizes are {', '.join(SIZE_FACTORS)}")
    return base.scaled(factor)


def size_class(type_name: str, height: float) -> str:
    """Return the size class whose height for this type is nearest the measured one."""
    nominal = OBJECT_SHAPES.get(type_name, DEFAULT_SHAPE).half_extents[2] * 2
    return min(SIZE_FACTORS, key=lambda name: abs(SIZE_FACTORS[name] * nominal - height))


Rgba = tuple[float, float, float, float]

COLOURS: dict[str, Rgba] = {
    "red": (0.85, 0.1, 0.1, 1.0),
    "green": (0.1, 0.7, 0.2, 1.0),
    "blue": (0.15, 0.3, 0.9, 1.0),
    "yellow": (0.95, 0.85, 0.1, 1.0),
    "orange": (1.0, 0.55, 0.05, 1.0),
    "brown": (0.5, 0.3, 0.1, 1.0),
    "white": (0.95, 0.95, 0.95, 1.0),
    "black": (0.08, 0.08, 0.08, 1.0),
    "grey": (0.5, 0.5, 0.5, 1.0),
    "purple": (0.55, 0.2, 0.7, 1.0),
    "pink": (1.0, 0.6, 0.75, 1.0),
}
DEFAULT_OBJECT_COLOUR: Rgba = COLOURS["grey"]


def colour_rgba(name: str | None) -> Rgba:
    """Return the RGBA of a colour name; unknown names or None give grey."""
    return COLOURS.get(name or "", DEFAULT_OBJECT_COLOUR)


SHADE_RANGE = (0.45, 1.05)
"""How much darker (or, where a face catches the light square on, lighter) a surface
looks than its own colour. A book's spine turned from the light renders at 0.6 of its
colour: the red book shaded is darker red, not brown."""
SHADE_COST = 0.02
"""What darkening costs a colour name, so that of two names one shade apart (white and
grey, orange and brown) the one needing less shade is taken."""


def nearest_colour(rgb: tuple[float, float, float]) -> str:
    """Return the colour name nearest an RGB triple in 0..1 (what perception reports).

    Each name is tried at the shade that fits the pixels best (within SHADE_RANGE),
    since shading scales a colour rather than moving it toward another.
    """

    def cost(name: str) -> float:
        own = COLOURS[name][:3]
        shade = sum(a * b for a, b in zip(rgb, own, strict=True)) / sum(c * c for c in own)
        shade = min(max(shade, SHADE_RANGE[0]), SHADE_RANGE[1])
        misfit = sum((a - shade * b) ** 2 for a, b in zip(rgb, own, strict=True))
        return misfit + SHADE_COST * (1.0 - shade) ** 2

    return min(COLOURS, key=cost)


FURNITURE_COLOURS: dict[str, Rgba] = {
    "table": (0.6, 0.42, 0.25, 1.0),
    "desk": (0.55, 0.4, 0.28, 1.0),
    "cupboard": (0.7, 0.6, 0.45, 1.0),
    "fridge": (0.85, 0.88, 0.9, 1.0),
    "counter": (0.65, 0.65, 0.6, 1.0),
    "sofa": (0.35, 0.3, 0.55, 1.0),
    "bed": (0.75, 0.7, 0.8, 1.0),
    "nightstand": (0.5, 0.35, 0.2, 1.0),
    "bookshelf": (0.45, 0.3, 0.18, 1.0),
    "wardrobe": (0.5, 0.38, 0.25, 1.0),
}
DEFAULT_FURNITURE_COLOUR: Rgba = (0.55, 0.45, 0.35, 1.0)
WALL_COLOUR: Rgba = (0.82, 0.8, 0.76, 1.0)
FLOOR_COLOUR: Rgba = (0.7, 0.7, 0.68, 1.0)
DOOR_COLOUR: Rgba = (0.4, 0.25, 0.12, 1.0)
PERSON_COLOUR: Rgba = (0.95, 0.75, 0.6, 1.0)
BLOCK_COLOUR: Rgba = (0.9, 0.5, 0.1, 1.0)
