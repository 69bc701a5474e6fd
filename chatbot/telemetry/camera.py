"""The head camera: a pinhole under the robot's transform, its images compressed.

Each shot places the camera (``robot/camera``) by a Transform3D in the robot's frame,
looking from the shot's eye at its target, so the 3D view draws the frustum where the
robot looked and projects the image into it. The RGB image is a JPEG (a raw 160x120
frame is 57 kB, the JPEG a few); the segmentation stays lossless, one byte a pixel
while there are fewer than 256 classes.
"""

from __future__ import annotations

import math

import numpy as np
import rerun as rr

from chatbot.telemetry.paths import CAMERA, CAMERA_RGB, CAMERA_SEGMENTATION
from sim.scene import CameraShot, Vec3

JPEG_QUALITY = 70
IMAGE_PLANE_M = 0.6
"""How far in front of the camera the 3D view draws the image."""


class CameraLog:
    """The camera of one recording: pose, intrinsics, images and class names."""

    def __init__(self, stream: rr.RecordingStream) -> None:
        self.stream = stream
        self._class_ids: dict[str, int] = {}
        self._intrinsics: tuple[int, int, float] | None = None

    def log_shot(self, shot: CameraShot, robot_pose: tuple[float, float, float]) -> None:
        self._log_pinhole(shot)
        translation, quaternion = camera_in_robot(shot.eye, shot.target, robot_pose)
        self.stream.log(
            CAMERA,
            rr.Transform3D(translation=translation, quaternion=rr.Quaternion(xyzw=quaternion)),
        )
        rgb = np.frombuffer(shot.rgb, dtype=np.uint8).reshape(shot.height, shot.width, 3)
        image = rr.Image(rgb, color_model="RGB").compress(jpeg_quality=JPEG_QUALITY)
        self.stream.log(CAMERA_RGB, image)
        self.stream.log(CAMERA_SEGMENTATION, rr.SegmentationImage(self._classes(shot)))

    def _log_pinhole(self, shot: CameraShot) -> None:
        intrinsics = (shot.width, shot.height, shot.fov_y_deg)
        if shot.fov_y_deg <= 0 or intrinsics == self._intrinsics:
            return
        self.stream.log(
            CAMERA,
            rr.Pinhole(
                focal_length=shot.height / 2 / math.tan(math.radians(shot.fov_y_deg) / 2),
                width=shot.width,
                height=shot.height,
                camera_xyz=rr.ViewCoordinates.RDF,
                image_plane_distance=IMAGE_PLANE_M,
            ),
            static=True,
        )
        self._intrinsics = intrinsics

    def _classes(self, shot: CameraShot) -> np.ndarray:
        """Return the segmentation as class ids (0: background), naming new classes."""
        ids = np.frombuffer(shot.segmentation, dtype="<i4").reshape(shot.height, shot.width)
        names = dict(shot.class_names)
        classes = np.zeros(ids.shape, dtype=np.uint16)
        new_classes = False
        for body in np.unique(ids).tolist():
            name = names.get(body, "")
            if body < 0 or not name:
                continue
            if name not in self._class_ids:
                self._class_ids[name] = len(self._class_ids) + 1
                new_classes = True
            classes[ids == body] = self._class_ids[name]
        if new_classes:
            self.stream.log(
                CAMERA_SEGMENTATION,
                rr.AnnotationContext([(cid, name) for name, cid in self._class_ids.items()]),
                static=True,
            )
        return classes.astype(np.uint8) if len(self._class_ids) < 256 else classes


def camera_in_robot(
    eye: Vec3, target: Vec3, robot_pose: tuple[float, float, float]
) -> tuple[list[float], list[float]]:
    """Return the camera's translation and quaternion (x, y, z, w) in the robot's frame.

    The camera's axes are right, down, forward (rerun's RDF), forward from the eye to
    the target; a camera looking straight down takes the robot's heading as up.
    """
    x, y, yaw = robot_pose
    turn = np.array(
        [[math.cos(yaw), -math.sin(yaw), 0.0], [math.sin(yaw), math.cos(yaw), 0.0], [0, 0, 1]]
    )
    offset = np.array(eye) - np.array([x, y, 0.0])
    forward = np.array(target, dtype=float) - np.array(eye, dtype=float)
    forward /= np.linalg.norm(forward) or 1.0
    right = np.cross(forward, [0.0, 0.0, 1.0])
    if np.linalg.norm(right) < 1e-6:
        right = np.cross(forward, turn[:, 0])
    right /= np.linalg.norm(right)
    down = np.cross(forward, right)
    in_robot = turn.T @ np.column_stack([right, down, forward])
    return (turn.T @ offset).tolist(), _quaternion(in_robot)


def _quaternion(m: np.ndarray) -> list[float]:
    """Return the unit quaternion (x, y, z, w) of a rotation matrix."""
    trace = m[0, 0] + m[1, 1] + m[2, 2]
    if trace > 0:
        s = 2.0 * math.sqrt(trace + 1.0)
        q = [(m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, s / 4]
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        q = [s / 4, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s, (m[2, 1] - m[1, 2]) / s]
    elif m[1, 1] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        q = [(m[0, 1] + m[1, 0]) / s, s / 4, (m[1, 2] + m[2, 1]) / s, (m[0, 2] - m[2, 0]) / s]
    else:
        s = 2.0 * math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        q = [(m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, s / 4, (m[1, 0] - m[0, 1]) / s]
    return [float(v) for v in q]
