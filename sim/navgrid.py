"""Paths over free floor: an occupancy grid of the house and A* on it.

The grid marks a cell blocked when the robot's base, centred there, would touch a wall,
furniture, a closed door or a person it knows of; a path may only use the cells of the
rooms it is allowed in (the room for moveTo, the two rooms of the door for moveIn), so
it really goes through the door the plan named. Pure Python over the WorldSpec, no
pybullet: obstacles the robot does not know of (a blocked doorway) it meets on the way.
"""

from __future__ import annotations

import copy
import heapq
import math
from collections.abc import Iterable

from kb import geometry
from kb.worldspec import WorldSpec
from sim import layout

Point = tuple[float, float]
Cell = tuple[int, int]

RESOLUTION = 0.1
CLEARANCE = layout.ROBOT_RADIUS + 0.03


class NavGrid:
    """Blocked cells of the house for a robot of radius CLEARANCE."""

    def __init__(self, world: WorldSpec) -> None:
        self.world = world
        self.x0 = min(r.x[0] for r in world.rooms)
        self.y0 = min(r.y[0] for r in world.rooms)
        self.nx = math.ceil((max(r.x[1] for r in world.rooms) - self.x0) / RESOLUTION)
        self.ny = math.ceil((max(r.y[1] for r in world.rooms) - self.y0) / RESOLUTION)
        self.blocked = [[False] * self.ny for _ in range(self.nx)]
        for wall in layout.walls_of(world):
            self._block_rect(
                (
                    (wall.centre[0] - wall.half[0], wall.centre[0] + wall.half[0]),
                    (wall.centre[1] - wall.half[1], wall.centre[1] + wall.half[1]),
                )
            )
        for item in world.furniture:
            self._block_rect(item.footprint)

    def with_obstacles(
        self, closed_doors: Iterable[str] = (), people: Iterable[Point] = ()
    ) -> NavGrid:
        """Return a copy with closed doors and people blocked as well."""
        grid = copy.copy(self)
        grid.blocked = [column[:] for column in self.blocked]
        t, w = layout.WALL_THICKNESS / 2, layout.DOOR_WIDTH / 2
        for door_id in closed_doors:
            door = self.world.door(door_id)
            assert door is not None
            x, y = door.at
            if layout.door_axis(self.world, door) == 1:
                grid._block_rect(((x - w, x + w), (y - t, y + t)))
            else:
                grid._block_rect(((x - t, x + t), (y - w, y + w)))
        for x, y in people:
            r = layout.PERSON_RADIUS
            grid._block_rect(((x - r, x + r), (y - r, y + r)))
        return grid

    def _block_rect(self, rect: geometry.Rect) -> None:
        (x0, x1), (y0, y1) = rect
        i0, i1 = self._index(x0 - CLEARANCE, self.x0), self._index(x1 + CLEARANCE, self.x0)
        j0, j1 = self._index(y0 - CLEARANCE, self.y0), self._index(y1 + CLEARANCE, self.y0)
        for i in range(max(i0, 0), min(i1 + 1, self.nx)):
            cx = self.x0 + (i + 0.5) * RESOLUTION
            for j in range(max(j0, 0), min(j1 + 1, self.ny)):
                cy = self.y0 + (j + 0.5) * RESOLUTION
                dx = max(x0 - cx, 0.0, cx - x1)
                dy = max(y0 - cy, 0.0, cy - y1)
                if dx * dx + dy * dy < CLEARANCE * CLEARANCE:
                    self.blocked[i][j] = True

    def _index(self, value: float, origin: float) -> int:
        return int(math.floor((value - origin) / RESOLUTION))

    def cell(self, point: Point) -> Cell:
        return (self._index(point[0], self.x0), self._index(point[1], self.y0))

    def centre(self, cell: Cell) -> Point:
        return (self.x0 + (cell[0] + 0.5) * RESOLUTION, self.y0 + (cell[1] + 0.5) * RESOLUTION)

    def free(self, point: Point, rooms: tuple[str, ...]) -> bool:
        """Return True if the robot may stand at the point within these rooms."""
        i, j = self.cell(point)
        return self._usable((i, j), self._rects(rooms))

    def _rects(self, rooms: tuple[str, ...]) -> list[geometry.Rect]:
        rects = []
        for room_id in rooms:
            room = self.world.room(room_id)
            assert room is not None
            rects.append((room.x, room.y))
        return rects

    def _usable(self, cell: Cell, rects: list[geometry.Rect]) -> bool:
        i, j = cell
        if not (0 <= i < self.nx and 0 <= j < self.ny) or self.blocked[i][j]:
            return False
        centre = self.centre(cell)
        return any(geometry.contains(rect, centre) for rect in rects)

    def nearest_free(
        self, point: Point, rooms: tuple[str, ...], within: float = 0.6
    ) -> Point | None:
        """Return the free cell centre nearest the point (up to ``within`` metres), or None."""
        rects = self._rects(rooms)
        ci, cj = self.cell(point)
        reach = int(within / RESOLUTION)
        best: tuple[float, Cell] | None = None
        for i in range(ci - reach, ci + reach + 1):
            for j in range(cj - reach, cj + reach + 1):
                if self._usable((i, j), rects):
                    d = math.dist(self.centre((i, j)), point)
                    if d <= within and (best is None or d < best[0]):
                        best = (d, (i, j))
        return None if best is None else self.centre(best[1])

    def path(self, start: Point, goal: Point, rooms: tuple[str, ...]) -> list[Point] | None:
        """Return waypoints from start to goal over free cells of these rooms, or None.

        The start cell is allowed even if blocked (the robot stands where it stands).
        """
        rects = self._rects(rooms)
        s, g = self.cell(start), self.cell(goal)
        if not self._usable(g, rects):
            return None
        frontier: list[tuple[float, float, Cell]] = [(0.0, 0.0, s)]
        came: dict[Cell, Cell | None] = {s: None}
        cost: dict[Cell, float] = {s: 0.0}
        while frontier:
            _, so_far, current = heapq.heappop(frontier)
            if current == g:
                break
            if so_far > cost[current]:
                continue
            for di, dj, step in _MOVES:
                nxt = (current[0] + di, current[1] + dj)
                if not self._usable(nxt, rects):
                    continue
                new = so_far + step
                if new < cost.get(nxt, math.inf):
                    cost[nxt] = new
                    came[nxt] = current
                    h = math.hypot(g[0] - nxt[0], g[1] - nxt[1])
                    heapq.heappush(frontier, (new + h, new, nxt))
        if g not in came:
            return None
        cells = [g]
        while (prev := came[cells[-1]]) is not None:
            cells.append(prev)
        cells.reverse()
        return [start] + self._shortcut(cells[1:-1], rects) + [goal]

    def _shortcut(self, cells: list[Cell], rects: list[geometry.Rect]) -> list[Point]:
        """Return the cells' centres with the corners a straight line can skip removed."""
        if not cells:
            return []
        kept = [cells[0]]
        for index in range(1, len(cells) - 1):
            if not self._line_free(kept[-1], cells[index + 1], rects):
                kept.append(cells[index])
        kept.append(cells[-1])
        return [self.centre(c) for c in kept]

    def _line_free(self, a: Cell, b: Cell, rects: list[geometry.Rect]) -> bool:
        steps = max(abs(b[0] - a[0]), abs(b[1] - a[1])) * 2
        for k in range(steps + 1):
            t = k / steps if steps else 0.0
            cell = (round(a[0] + (b[0] - a[0]) * t), round(a[1] + (b[1] - a[1]) * t))
            if not self._usable(cell, rects):
                return False
        return True


_MOVES = [
    (1, 0, 1.0),
    (-1, 0, 1.0),
    (0, 1, 1.0),
    (0, -1, 1.0),
    (1, 1, math.sqrt(2)),
    (1, -1, math.sqrt(2)),
    (-1, 1, math.sqrt(2)),
    (-1, -1, math.sqrt(2)),
]
