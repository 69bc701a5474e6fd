"""The camera's pose in the robot's frame: it looks where the shot looked, image upright."""

from __future__ import annotations

import math

import numpy as np
import pytest

from chatbot.telemetry.camera import camera_in_robot


def rotate(quaternion: list[float], vector: tuple[float, float, float]) -> np.ndarray:
    x, y, z, w = quaternion
    q = np.array([x, y, z])
    v = np.array(vector, dtype=float)
    return np.asarray(v + 2 * np.cross(q, np.cross(q, v) + w * v))


def test_a_camera_looking_ahead_has_its_forward_axis_along_the_robots_x() -> None:
    translation, quaternion = camera_in_robot((1.0, 2.0, 1.4), (3.0, 2.0, 1.4), (1.0, 2.0, 0.0))
    assert translation == pytest.approx([0.0, 0.0, 1.4])
    assert rotate(quaternion, (0, 0, 1)) == pytest.approx([1, 0, 0])  # forward
    assert rotate(quaternion, (0, 1, 0)) == pytest.approx([0, 0, -1])  # image down is down


def test_the_camera_turns_with_the_robot() -> None:
    # the robot faces north (+y) and the camera looks north: ahead, in the robot's frame
    translation, quaternion = camera_in_robot(
        (0.0, 0.2, 1.4), (0.0, 3.0, 1.0), (0.0, 0.0, math.pi / 2)
    )
    assert translation == pytest.approx([0.2, 0.0, 1.4], abs=1e-9)
    forward = rotate(quaternion, (0, 0, 1))
    assert forward[0] > 0.9 and forward[1] == pytest.approx(0, abs=1e-9) and forward[2] < 0


def test_a_camera_looking_straight_down_still_has_an_orientation() -> None:
    _, quaternion = camera_in_robot((0.0, 0.0, 1.4), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    assert np.linalg.norm(quaternion) == pytest.approx(1.0)
    assert rotate(quaternion, (0, 0, 1)) == pytest.approx([0, 0, -1])
