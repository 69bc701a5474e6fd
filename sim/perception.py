"""The head camera and what perception makes of its images.

A look renders RGB and a segmentation mask (pybullet's tiny renderer, so it works
headless). Every body with enough pixels in the mask is a detection: specific objects
by their label, similar ones by their type, people by their id (face recognition).
Colour is read from the pixels, size is measured from the body's extent; place (`on`,
`near`, `held_by`) comes from where the thing is. A place is `searched` when all four
corners of its top are inside the image, seen from above, with nothing in the way and
near enough that the smallest object there would be detected, so what is not seen there
is not there. Every look applies that test, the glances while driving included, so the
robot learns what is missing from a place it passes before it gets there.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import pybullet as pb

from kb.robot import Detection
from kb.worldspec import FurnitureSpec, ObjectSpec
from sim.house import House, Thing
from sim.layout import nearest_furniture
from sim.scene import CameraShot, Vec3
from sim.shapes import nearest_colour, size_class

WIDTH, HEIGHT = 160, 120
FOV = 70.0
NEAR, FAR = 0.05, 8.0
MIN_PIXELS = 4
"""Fewer pixels than this is noise, not a detection."""
MIN_COLOUR_PIXELS = 12
"""Below this a far, small object's few edge pixels would name the wrong colour."""
SEARCH_RANGE = 2.2
"""Metres from the eye to every corner of a top for a look to search it in passing.

Measured: a small coke covers 11 pixels or more up to 2.15 m and drops below
MIN_PIXELS from 2.4 m, wherever it is in the image; past this an absence is not news.
"""
SURVEY_RANGE = 3.0
"""The same for a look at the place the robot stands at (findObj's survey).

Beds and sofas have far corners 2.3-2.7 m from every side the robot can stand at;
they stay searchable from there, as before.
"""
CORNER_INSET = 0.03
"""Metres in from a corner, and up from the top, that the occlusion ray aims at, so it
does not graze the furniture's own edge."""
RAY_START = 0.15
"""Metres from the eye along the ray where it starts, clear of the robot's own head."""


@dataclass(frozen=True)
class Look:
    """One render and what was recognised in it."""

    shot: CameraShot
    detections: tuple[Detection, ...]
    searched: tuple[str, ...]
    doors: tuple[tuple[str, bool], ...]
    corners: frozenset[int] = frozenset()
    """Which corners (0-3) of the top of the place looked at were in the image."""


class Camera:
    """Renders from an eye to a target and turns the mask into detections."""

    def __init__(self, client: Any, house: House) -> None:
        self.client = client
        self.house = house
        self.projection = client.computeProjectionMatrixFOV(FOV, WIDTH / HEIGHT, NEAR, FAR)

    def look(self, eye: Vec3, target: Vec3, robot_room: str, place: str | None = None) -> Look:
        """Return what the camera sees from ``eye`` looking at ``target``.

        ``place`` names the furniture looked at, whose visible corners the Look reports.
        """
        view = self.client.computeViewMatrix(eye, target, (0, 0, 1))
        _, _, rgba, _, seg = self.client.getCameraImage(
            WIDTH, HEIGHT, view, self.projection, renderer=pb.ER_TINY_RENDERER
        )
        rgb = np.asarray(rgba, dtype=np.uint8).reshape(HEIGHT, WIDTH, 4)[:, :, :3]
        mask = np.asarray(seg, dtype=np.int32).reshape(HEIGHT, WIDTH)
        detections = self._detections(mask, rgb, robot_room)
        clip = np.asarray(self.projection).reshape(4, 4).T @ np.asarray(view).reshape(4, 4).T
        searched = tuple(
            item.id
            for item in self.house.world.furniture
            if item.placement
            and item.room == robot_room
            and len(self._corners(clip, item.id, eye, SEARCH_RANGE)) == 4
        )
        doors = tuple(
            (door.id, self.house.door_open[door.id])
            for door in self.house.world.doors
            if robot_room in door.rooms and _in_view(clip, (door.at[0], door.at[1], 1.0))
        )
        ids = sorted({int(b) for b in np.unique(mask) if b >= 0})
        names = tuple((b, self.house.body_of.get(b, "")) for b in ids)
        shot = CameraShot(
            WIDTH,
            HEIGHT,
            rgb.tobytes(),
            mask.astype("<i4").tobytes(),
            eye,
            target,
            detections,
            names,
            FOV,
        )
        corners = frozenset() if place is None else self._corners(clip, place, eye, SURVEY_RANGE)
        return Look(shot, detections, searched, doors, corners)

    def _detections(self, mask: np.ndarray, rgb: np.ndarray, room: str) -> tuple[Detection, ...]:
        bodies, counts = np.unique(mask[mask >= 0], return_counts=True)
        by_body = {t.body: t for t in self.house.things.values()}
        found = []
        for body, count in zip(bodies.tolist(), counts.tolist(), strict=True):
            thing = by_body.get(body)
            if thing is None or count < MIN_PIXELS:
                continue
            mean = _lit_colour(rgb[mask == body])
            position = self.house.position(thing.id)
            if thing.kind == "person":
                found.append(
                    Detection(
                        thing.id,
                        "human",
                        self.house.world.room_at(position[:2]) or room,
                        near=self._near(position),
                        position=position,
                    )
                )
                continue
            found.append(
                Detection(
                    thing.label,
                    thing.type,
                    self.house.world.room_at(position[:2]) or room,
                    on=self.house.resting_on(thing.id),
                    held_by=thing.held_by,
                    position=position,
                    size=size_class(thing.type, self._height(thing.body)),
                    owner=_owner_shown(thing),
                    colour=(
                        nearest_colour((float(mean[0]), float(mean[1]), float(mean[2])))
                        if count >= MIN_COLOUR_PIXELS
                        else None
                    ),
                )
            )
        return tuple(sorted(found, key=lambda d: (d.label, d.position)))

    def _height(self, body: int) -> float:
        low, high = self.client.getAABB(body)
        return float(high[2] - low[2])

    def _near(self, position: Vec3) -> str | None:
        """Return the furniture nearest a person (within 1.5 m of its edge), or None."""
        return nearest_furniture(self.house.world, (position[0], position[1]))

    def _corners(
        self, clip: np.ndarray, furniture_id: str, eye: Vec3, reach: float
    ) -> frozenset[int]:
        """Return which corners of a top are in view: in the image, unoccluded, near.

        None when the eye is not above the top (its surface cannot be seen from there).
        """
        item = self.house.world.furniture_by_id(furniture_id)
        if item is None or eye[2] <= item.size[2]:
            return frozenset()
        (x0, x1), (y0, y1) = item.footprint
        z = item.size[2]
        corners = [(x0, y0, z), (x1, y0, z), (x0, y1, z), (x1, y1, z)]
        framed = [
            i for i, c in enumerate(corners) if math.dist(eye, c) <= reach and _in_view(clip, c)
        ]
        if not framed:
            return frozenset()
        cx, cy = item.at
        aims = [_toward(corners[i], (cx, cy, z), CORNER_INSET) for i in framed]
        aims = [(ax, ay, az + CORNER_INSET) for ax, ay, az in aims]
        starts = [_toward(eye, aim, RAY_START) for aim in aims]
        hits = self.client.rayTestBatch(starts, aims)
        allowed = {-1, self.house.furniture_body.get(furniture_id, -1)}
        allowed |= {self.house.things[o].body for o in self.house.on(furniture_id)}
        return frozenset(i for i, hit in zip(framed, hits, strict=True) if hit[0] in allowed)


def within_search_range(item: FurnitureSpec, eye: Vec3) -> bool:
    """Return True if every corner of a top is within SEARCH_RANGE of the eye."""
    (x0, x1), (y0, y1) = item.footprint
    z = item.size[2]
    return all(math.dist(eye, (x, y, z)) <= SEARCH_RANGE for x in (x0, x1) for y in (y0, y1))


def _toward(start: Vec3, end: Vec3, distance: float) -> Vec3:
    """Return the point ``distance`` from ``start`` toward ``end`` (``end`` if nearer)."""
    gap = math.dist(start, end)
    if gap <= distance:
        return end
    t = distance / gap
    return (
        start[0] + (end[0] - start[0]) * t,
        start[1] + (end[1] - start[1]) * t,
        start[2] + (end[2] - start[2]) * t,
    )


def _lit_colour(pixels: np.ndarray) -> np.ndarray:
    """Return the colour of the best-lit pixels (0..1): shading darkens the rest.

    The brightest 10% face the light almost square on, so they show the surface's own
    colour; the mean of all pixels would call a white cup grey.
    """
    values = pixels.astype(np.float64) / 255.0
    brightness = values.sum(axis=1)
    keep = max(1, len(values) // 10)
    lit: np.ndarray = values[np.argsort(brightness)[-keep:]].mean(axis=0)
    return lit


def _in_view(clip: np.ndarray, point: Vec3) -> bool:
    """Return True if a world point projects inside the image, in front of the camera."""
    p = clip @ np.array([point[0], point[1], point[2], 1.0])
    if p[3] <= 1e-6:
        return False
    x, y, z = p[0] / p[3], p[1] / p[3], p[2] / p[3]
    return bool(-1.0 <= x <= 1.0 and -1.0 <= y <= 1.0 and -1.0 <= z <= 1.0)


def _owner_shown(thing: Thing) -> str | None:
    """Return whose a personal thing is: one with a label of its own and an owner (the
    name on Alex's cup); perception cannot tell whose a thing of a kind is otherwise."""
    owner = thing.spec.owner if isinstance(thing.spec, ObjectSpec) else None
    return owner if owner and thing.label != thing.type else None
