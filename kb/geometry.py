"""Plane geometry of a house: rectangles, shared walls, points on walls.

Rectangles are ((x low, x high), (y low, y high)) in metres. Touching is not
overlapping: furniture may stand against a wall or against other furniture.
"""

from __future__ import annotations

Interval = tuple[float, float]
Rect = tuple[Interval, Interval]
Segment = tuple[tuple[float, float], tuple[float, float]]

EPS = 1e-6


def overlap_length(a: Interval, b: Interval) -> float:
    """Return how long two intervals overlap (0 or less when they do not)."""
    return min(a[1], b[1]) - max(a[0], b[0])


def overlaps(a: Rect, b: Rect) -> bool:
    """Return True if two rectangles share some area (touching edges do not count)."""
    return overlap_length(a[0], b[0]) > EPS and overlap_length(a[1], b[1]) > EPS


def inside(inner: Rect, outer: Rect) -> bool:
    """Return True if ``inner`` lies within ``outer`` (edges may coincide)."""
    return all(
        outer[axis][0] - EPS <= inner[axis][0] and inner[axis][1] <= outer[axis][1] + EPS
        for axis in (0, 1)
    )


def contains(rect: Rect, point: tuple[float, float]) -> bool:
    """Return True if the point is in the rectangle or on its edge."""
    return all(rect[axis][0] - EPS <= point[axis] <= rect[axis][1] + EPS for axis in (0, 1))


def shared_wall(a: Rect, b: Rect) -> Segment | None:
    """Return the wall segment two rectangles share, or None if they only meet at a corner.

    A shared wall is a common edge of positive length: a.x high == b.x low (or the
    other way round, or the same along y) with the other axis overlapping.
    """
    for axis in (0, 1):
        other = 1 - axis
        for wall in (a[axis][1], a[axis][0]):
            facing = b[axis][0] if wall == a[axis][1] else b[axis][1]
            if abs(wall - facing) > EPS:
                continue
            low = max(a[other][0], b[other][0])
            high = min(a[other][1], b[other][1])
            if high - low <= EPS:
                continue
            if axis == 0:
                return ((wall, low), (wall, high))
            return ((low, wall), (high, wall))
    return None


def on_segment(point: tuple[float, float], segment: Segment) -> bool:
    """Return True if the point lies on an axis-aligned segment."""
    (x0, y0), (x1, y1) = segment
    return contains(((min(x0, x1), max(x0, x1)), (min(y0, y1), max(y0, y1))), point)
