"""The head camera and what perception makes of its images.

A look renders RGB and a segmentation mask (pybullet's tiny renderer, so it works
headless). Every body with enough pixels in the mask is a detection: specific objects
by their label, similar ones by their type, people by their id (face recognition).
Colour is read from the pixels, size is measured from the body's extent; place (`on`,
`near`, `held_by`) comes from where the thing is. A place is `searched` when all four
corners of its top are inside the image, so what is not seen there is not there.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import pybullet as pb

from kb.robot import Detection
from sim.house import House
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
            if item.placement and item.room == robot_room and self._top_in_view(clip, item.id, eye)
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
        )
        corners = frozenset() if place is None else self._corners(clip, place, eye)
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

    def _top_in_view(self, clip: np.ndarray, furniture_id: str, eye: Vec3) -> bool:
        return len(self._corners(clip, furniture_id, eye)) == 4

    def _corners(self, clip: np.ndarray, furniture_id: str, eye: Vec3) -> frozenset[int]:
        """Return which corners of a top are in the image (none from over 3 m away)."""
        item = self.house.world.furniture_by_id(furniture_id)
        if item is None or math.dist(eye[:2], item.at) > 3.0:
            return frozenset()
        (x0, x1), (y0, y1) = item.footprint
        z = item.size[2]
        corners = [(x0, y0, z), (x1, y0, z), (x0, y1, z), (x1, y1, z)]
        return frozenset(i for i, c in enumerate(corners) if _in_view(clip, c))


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
