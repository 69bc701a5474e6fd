"""The robot drawn from its URDF: the model logged once, then moved by transforms only.

rerun's URDF loader logs the links' shapes as static data in URDF frames (base_link,
upper_arm, ...). The URDF's root frame hangs under the ``robot`` entity's frame, whose
Transform3D is the base's pose in the house; each moving joint gets a Transform3D from
its parent link's frame to its child's. Both are logged only when they change: a robot
standing still costs nothing.
"""

from __future__ import annotations

import math

import rerun as rr
import rerun.urdf as rru

from chatbot.telemetry.paths import ROBOT, ROBOT_JOINTS

MOVED_M = 0.002
"""A base that moved less than this (or turned less than MOVED_RAD) is not re-logged."""
MOVED_RAD = 0.002


class RobotModel:
    """The robot in one recording: its URDF model, base pose and joint positions."""

    def __init__(self, stream: rr.RecordingStream) -> None:
        self.stream = stream
        self._tree: rru.UrdfTree | None = None
        self._urdf = ""
        self._pose: tuple[float, float, float] | None = None
        self._joints: dict[str, float] = {}

    def log_model(self, urdf: str) -> None:
        """Log the URDF's shapes and fixed transforms as static data, once per file."""
        if not urdf or urdf == self._urdf:
            return
        tree = rru.UrdfTree.from_file_path(
            urdf, ROBOT, static_transform_entity_path=f"/{ROBOT_JOINTS}/origins"
        )
        tree.log_urdf_to_recording(self.stream)
        # The URDF's root frame is the robot entity's frame, which the base pose moves.
        self.stream.log(
            f"{ROBOT_JOINTS}/root",
            rr.Transform3D(parent_frame=f"tf#/{ROBOT}", child_frame=tree.root_link().name),
            static=True,
        )
        self._tree, self._urdf, self._joints = tree, urdf, {}

    def log_pose(
        self, pose: tuple[float, float, float], joints: tuple[tuple[str, float], ...]
    ) -> None:
        """Log the base pose and the joints that moved since they were last logged."""
        if self._pose is None or _moved(self._pose, pose):
            x, y, yaw = pose
            self.stream.log(
                ROBOT,
                rr.Transform3D(
                    translation=[x, y, 0.0],
                    rotation_axis_angle=rr.RotationAxisAngle(axis=[0, 0, 1], radians=yaw),
                ),
            )
            self._pose = pose
        if self._tree is None:
            return
        for name, value in joints:
            last = self._joints.get(name)
            if last is not None and abs(last - value) < MOVED_RAD:
                continue
            joint = self._tree.get_joint_by_name(name)
            if joint is None:
                continue  # a joint the URDF does not have: the sim and model disagree
            # clamp=False: the sim's value is what happened, limits or not
            self.stream.log(f"{ROBOT_JOINTS}/{name}", joint.compute_transform(value, clamp=False))
            self._joints[name] = value


def _moved(before: tuple[float, float, float], after: tuple[float, float, float]) -> bool:
    turned = abs(math.remainder(after[2] - before[2], math.tau))
    return math.dist(before[:2], after[:2]) >= MOVED_M or turned >= MOVED_RAD
