"""The sim's state as plain data, for whoever draws it (chatbot/telemetry logs it to rerun).

The sim never imports a viewer: it hands out these frozen records and a sink decides
what to do with them. Positions are metres in the house frame, quaternions (x, y, z, w).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from kb.robot import Detection

Vec3 = tuple[float, float, float]
Quat = tuple[float, float, float, float]
Rgba = tuple[float, float, float, float]


@dataclass(frozen=True)
class BoxGeom:
    """A box to draw: walls, floors, furniture (static) or door panels (moving)."""

    name: str
    kind: str
    """floor, wall, furniture, door or block."""
    centre: Vec3
    half_size: Vec3
    colour: Rgba
    label: str = ""


@dataclass(frozen=True)
class HouseScene:
    """What never moves: floors, walls and furniture."""

    name: str
    boxes: tuple[BoxGeom, ...]
    robot_urdf: str = ""
    """The robot's URDF file, for a viewer that draws the real robot ("" if unknown)."""


@dataclass(frozen=True)
class ThingPose:
    """An object or a person where it is now."""

    id: str
    kind: str
    """object or person."""
    label: str
    position: Vec3
    orientation: Quat
    half_size: Vec3
    colour: Rgba


@dataclass(frozen=True)
class CameraShot:
    """One head-camera render: RGB, segmentation and what perception made of it."""

    width: int
    height: int
    rgb: bytes
    """height x width x 3, row-major uint8."""
    segmentation: bytes
    """height x width int32 body ids (-1 background), row-major little-endian."""
    eye: Vec3
    target: Vec3
    detections: tuple[Detection, ...]
    class_names: tuple[tuple[int, str], ...] = ()
    """(body id, label) for the ids in the segmentation, to name its classes."""
    fov_y_deg: float = 0.0
    """The vertical field of view, for drawing the camera's frustum (0: unknown)."""


@dataclass(frozen=True)
class SceneFrame:
    """The moving part of the scene at one sim time."""

    time: float
    step: int
    """How many steps the robot has started (0 before the first)."""
    action: str
    """The step being executed, as text (e.g. "moveTo(desk, study)"), or ""."""
    robot_pose: tuple[float, float, float]
    """(x, y, yaw) of the base."""
    arm_points: tuple[Vec3, ...]
    """The arm's joint positions from the shoulder to the fingertips."""
    things: tuple[ThingPose, ...]
    doors: tuple[BoxGeom, ...]
    shot: CameraShot | None = None
    joints: tuple[tuple[str, float], ...] = ()
    """(URDF joint name, position) of every moving joint: radians, metres for fingers."""


FrameSink = Callable[[SceneFrame], None]
"""Where the sim hands its frames (called in the sim's thread or reader thread)."""
