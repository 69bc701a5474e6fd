"""The robot's body in pybullet: a kinematic base, a 5-DoF arm, a gripper, a head camera.

The URDF is sim/assets/robot.urdf. The base is set along its path each tick (no wheel
dynamics: the house's physics matters, the drive train does not); the arm is placed
by an analytic inverse kinematics for its yaw-and-three-pitch chain with the tool
pointing down, and held there by position motors while the physics steps.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import pybullet as pb

from sim.scene import Vec3

SHOULDER = (0.12, 0.0, 0.95)
"""The arm's yaw/shoulder joint in the base frame."""
UPPER_ARM, FOREARM = 0.45, 0.40
TOOL = 0.15
"""From the wrist pitch joint to the tool point between the fingertips."""
FINGER_OPEN = 0.11
ARM_JOINTS = ("arm_yaw", "shoulder", "elbow", "wrist_pitch", "wrist_roll")
FINGERS = ("finger_left", "finger_right")
HEAD = ("head_pan", "head_tilt")
JOINT_SPEED = 2.0
"""rad/s (and m/s for fingers): how fast the arm moves between poses."""

ArmPose = tuple[float, float, float, float, float]


def urdf_path() -> str:
    # beside this module, not by package name: a folder named sim/ in the working
    # directory would be the package `sim` (see kb/world.py, WORLDS)
    return str(Path(__file__).resolve().parent / "assets" / "robot.urdf")


class RobotBody:
    """The robot's multibody in one physics connection."""

    def __init__(self, client: Any, pose: tuple[float, float, float]) -> None:
        self.client = client
        self.body: int = client.loadURDF(urdf_path(), (pose[0], pose[1], 0.0), useFixedBase=True)
        self.joint: dict[str, int] = {}
        self.link: dict[str, int] = {}
        for index in range(client.getNumJoints(self.body)):
            info = client.getJointInfo(self.body, index)
            self.joint[info[1].decode()] = index
            self.link[info[12].decode()] = index
        self.pose = pose
        self.set_base(pose)
        self.arm: ArmPose = self.tuck_pose()
        self.set_arm(self.arm)
        self.fingers = FINGER_OPEN
        self.set_fingers(FINGER_OPEN)

    # -- base ---------------------------------------------------------------------------

    def set_base(self, pose: tuple[float, float, float]) -> None:
        self.pose = pose
        quat = self.client.getQuaternionFromEuler((0, 0, pose[2]))
        self.client.resetBasePositionAndOrientation(self.body, (pose[0], pose[1], 0.0), quat)

    def to_world(self, local: Vec3) -> Vec3:
        x, y, yaw = self.pose
        c, s = math.cos(yaw), math.sin(yaw)
        return (x + c * local[0] - s * local[1], y + s * local[0] + c * local[1], local[2])

    # -- arm ----------------------------------------------------------------------------

    def solve(self, tool: Vec3, finger_yaw: float | None = None) -> ArmPose | None:
        """Return the arm pose putting the tool point at ``tool`` pointing down, or None.

        ``finger_yaw`` is the world direction the fingers should close along (None: any).
        None is returned when the point is out of the arm's reach.
        """
        shoulder = self.to_world(SHOULDER)
        wrist = (tool[0], tool[1], tool[2] + TOOL)
        dx, dy = wrist[0] - shoulder[0], wrist[1] - shoulder[1]
        r, h = math.hypot(dx, dy), wrist[2] - shoulder[2]
        d = math.hypot(r, h)
        if d >= UPPER_ARM + FOREARM - 1e-3 or d <= abs(UPPER_ARM - FOREARM) + 1e-3:
            return None
        world_yaw = math.atan2(dy, dx) if r > 1e-6 else self.pose[2]
        down = math.atan2(-h, r)
        gamma = math.acos((UPPER_ARM**2 + d**2 - FOREARM**2) / (2 * UPPER_ARM * d))
        a1 = down - gamma  # elbow up
        ex, ez = UPPER_ARM * math.cos(a1), -UPPER_ARM * math.sin(a1)
        a2 = math.atan2(-(h - ez), r - ex)
        roll = 0.0
        if finger_yaw is not None:
            roll = _half_turn(world_yaw + math.pi / 2 - finger_yaw)
        yaw = _wrap(world_yaw - self.pose[2])
        return (yaw, a1, a2 - a1, math.pi / 2 - a2, roll)

    def tuck_pose(self) -> ArmPose:
        """Return the carrying pose: folded down behind the mast, out of the camera's view.

        The shoulder points down (1.2 rad) and the forearm back up (-1.0 rad) toward the
        rear left, the tool pointing down, so a held object hangs inside the base outline.
        """
        upper, fore = 1.2, -1.0
        return (math.pi - 0.5, upper, fore - upper, math.pi / 2 - fore, 0.0)

    def set_arm(self, pose: ArmPose) -> None:
        self.arm = pose
        self._set_joints(ARM_JOINTS, pose)

    def set_fingers(self, opening: float) -> None:
        self.fingers = opening
        self._set_joints(FINGERS, (opening, opening))

    def set_head(self, pan: float, tilt: float) -> None:
        self._set_joints(HEAD, (pan, tilt))

    def _set_joints(self, names: tuple[str, ...], values: tuple[float, ...]) -> None:
        c = self.client
        indices = [self.joint[n] for n in names]
        for index, value in zip(indices, values, strict=True):
            c.resetJointState(self.body, index, value)
        # Motors hold the pose while gravity and contacts act during the step.
        c.setJointMotorControlArray(
            self.body,
            indices,
            pb.POSITION_CONTROL,
            targetPositions=list(values),
            forces=[500.0] * len(indices),
        )

    def joint_values(self) -> tuple[tuple[str, float], ...]:
        """Return (name, position) of every joint that moves, for a viewer."""
        c = self.client
        moving = [
            (name, index)
            for name, index in self.joint.items()
            if c.getJointInfo(self.body, index)[2] != pb.JOINT_FIXED
        ]
        states = c.getJointStates(self.body, [index for _, index in moving])
        positions = [float(state[0]) for state in states]
        return tuple(zip([name for name, _ in moving], positions, strict=True))

    def tool_link(self) -> int:
        return self.link["tool_link"]

    def finger_links(self) -> tuple[int, int]:
        return (self.link["finger_left_link"], self.link["finger_right_link"])

    def tool_position(self) -> Vec3:
        state = self.client.getLinkState(self.body, self.tool_link(), computeForwardKinematics=True)
        return (float(state[4][0]), float(state[4][1]), float(state[4][2]))

    def arm_points(self) -> tuple[Vec3, ...]:
        """Return the world positions of shoulder, elbow, wrist, palm and tool point."""
        points = [self.to_world(SHOULDER)]
        for name in ("forearm", "wrist", "palm", "tool_link"):
            state = self.client.getLinkState(
                self.body, self.link[name], computeForwardKinematics=True
            )
            points.append((float(state[4][0]), float(state[4][1]), float(state[4][2])))
        return tuple(points)

    def camera_eye(self) -> Vec3:
        state = self.client.getLinkState(
            self.body, self.link["camera_link"], computeForwardKinematics=True
        )
        return (float(state[4][0]), float(state[4][1]), float(state[4][2]))

    def point_head(self, target: Vec3) -> Vec3:
        """Turn the pan-tilt head toward a point and return the camera's eye position."""
        head = self.to_world((-0.05, 0.0, 1.4))
        dx, dy, dz = (t - h for t, h in zip(target, head, strict=True))
        pan = _wrap(math.atan2(dy, dx) - self.pose[2])
        tilt = math.atan2(-dz, math.hypot(dx, dy))
        self.set_head(pan, tilt)
        return self.camera_eye()

    def touching(self, other: int, link: int, margin: float = 0.004) -> bool:
        return bool(self.client.getClosestPoints(self.body, other, margin, linkIndexA=link))


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2 * math.pi) - math.pi


def _half_turn(angle: float) -> float:
    """Return the angle modulo pi in [-pi/2, pi/2): a gripper closes the same both ways."""
    return (angle + math.pi / 2) % math.pi - math.pi / 2
