"""Skills that use the arm: pickup(O, L, G), putdown(O, L, G), give(O, H, G).

Control knowledge (paper V-B) decides the approach: the robot measures where the
object is and, if it is off to the side or out of the arm's reach, drives along the
furniture until it faces it. A grasp closes the fingers until both touch, fixes the
object to the tool, lifts, and checks that the object really rose with the gripper.
"""

from __future__ import annotations

import math

from kb.robot import ObjectRef, SkillStatus, Step
from sim import layout
from sim.body import FINGER_OPEN, JOINT_SPEED, ArmPose
from sim.engine import TIME_STEP, Sim
from sim.scene import Vec3
from sim.skills_look import describe, matches, survey
from sim.skills_nav import drive

Result = tuple[SkillStatus, str]
PRE_GRASP = 0.12
"""How far above the grasp point the tool waits before it goes down."""
LIFT = 0.12
LIFT_CHECK = 0.07
"""How much the object must rise with a LIFT for the grasp to count."""
FACING_TOLERANCE = 0.12
GRIP_DEPTH = 0.05
"""How far below an object's top the tool point holds it."""
RELEASE_OPENING = 0.025
"""How far the fingers open to let go: enough to free the object, not to hit others."""
SAFE_HEIGHT = 0.35
"""How high over a surface the tool travels, above whatever stands on it."""
RAISED = (0.2, 0.0, 1.3)
"""The tool's waypoint over the front of the base (base frame) between tuck and reach."""


def pickup(sim: Sim, step: Step) -> Result:
    """pickup(O, L, G): take object O from place L into gripper G."""
    if len(step.args) != 3:
        return SkillStatus.REFUSED, "pickup takes an object, a place and a gripper"
    object_id, place, gripper = step.args
    refused = _check_gripper(sim, gripper, want_empty=True) or _check_near(sim, place)
    if refused:
        return SkillStatus.REFUSED, refused
    ref = describe(sim, step, object_id)
    if ref is None:
        return SkillStatus.REFUSED, f"no description of {object_id!r} to pick"
    target = _choose(sim, place, ref)
    unclear = _unclear(sim, place, ref) if target is None else None
    if unclear is not None:
        # Too far to tell its colour or size: go and look closer (control knowledge).
        status, reason = _face(sim, unclear)
        if status is not SkillStatus.SUCCEEDED:
            return status, reason
        target = _choose(sim, place, ref)
    if target is None:
        what = " ".join(w for w in (ref.size, ref.colour, ref.label) if w)
        return SkillStatus.REFUSED, f"there is no {what} on {place}"
    status, reason = _face(sim, sim.house.position(target))
    if status is not SkillStatus.SUCCEEDED:
        return status, reason
    return _grasp(sim, target, gripper, place, said=object_id)


def _choose(sim: Sim, place: str, ref: ObjectRef) -> str | None:
    """Return the world object at the place that perception sees fitting the description.

    Of several, the one whose world id is the step's own id wins (a KB id the sim
    shares), then the nearest; None if the robot sees none.
    """
    _, detections = survey(sim, place)
    by_position = {_key(sim.house.position(t)): t for t in sim.house.on(place)}
    rx, ry, _ = sim.body.pose
    fits = []
    for d in detections:
        thing_id = by_position.get(_key(d.position))
        if d.on != place or thing_id is None or not matches(ref, d):
            continue
        distance = round(math.dist((rx, ry), d.position[:2]), 3)
        fits.append((thing_id != ref.id, distance, thing_id))
    return min(fits)[2] if fits else None


def _key(position: tuple[float, float, float]) -> tuple[float, float, float]:
    return (round(position[0], 3), round(position[1], 3), round(position[2], 3))


def _unclear(sim: Sim, place: str, ref: ObjectRef) -> Vec3 | None:
    """Return where a thing with the label stands whose colour the robot could not tell."""
    _, detections = survey(sim, place)
    for d in detections:
        if d.on == place and d.label == ref.label and ref.colour and d.colour is None:
            return d.position
    return None


def _face(sim: Sim, target: Vec3) -> Result:
    """Drive along the furniture to stand in front of a point if it is off to the side."""
    side = sim.side
    x, y, z = target
    if side is None:
        return SkillStatus.SUCCEEDED, "no side to move along"
    along = y if side.axis == 0 else x
    rx, ry, _ = sim.body.pose
    here = ry if side.axis == 0 else rx
    if abs(along - here) <= FACING_TOLERANCE and sim.body.solve((x, y, z)) is not None:
        return SkillStatus.SUCCEEDED, "in reach"
    low, high = side.span
    along = min(max(along, low + 0.1), high - 0.1)
    gx, gy, yaw = layout.approach_pose(side, along)
    spot = sim.nav_grid().nearest_free((gx, gy), (sim.room,), within=0.3)
    if spot is None:
        return SkillStatus.SUCCEEDED, "cannot move closer"
    return drive(sim, (spot[0], spot[1], yaw), (sim.room,), stay_near=True)


def _grasp(sim: Sim, target: str, gripper: str, place: str, said: str) -> Result:
    """Grasp world object ``target``; a failure names it ``said``, the step's own id,
    which the one who asked knows it by ("pepsi_1", told back as "the pepsi")."""
    house, body = sim.house, sim.body
    thing = house.things[target]
    x, y, z = house.position(target)
    top = z - thing.half_size[2]
    # Hold it just under its top: the palm stays clear of tall things, the fingertips
    # clear of the surface under short ones.
    tool_z = max(z + thing.half_size[2] - GRIP_DEPTH, top + 0.025)
    finger_yaw = 0.0 if thing.half_size[0] <= thing.half_size[1] else math.pi / 2
    safe = _safe_pose(sim, (x, y), top, finger_yaw)
    above = body.solve((x, y, tool_z + PRE_GRASP), finger_yaw)
    at = body.solve((x, y, tool_z), finger_yaw)
    lifted = body.solve((x, y, tool_z + LIFT), finger_yaw)
    if safe is None or above is None or at is None or lifted is None:
        return SkillStatus.FAILED, f"{said} on {place} is out of the arm's reach"
    opening = min(FINGER_OPEN, max(thing.half_size[:2]) + 0.025)
    _fingers(sim, opening)
    _arm_out(sim, safe)
    move_arm(sim, above)
    move_arm(sim, at)
    if not _close_on(sim, thing.body):
        _fingers(sim, opening)
        _arm_back(sim, safe)
        return SkillStatus.FAILED, f"the gripper closed on nothing where {said} was"
    if sim.grasp_slips.get(target, 0) > 0:
        sim.grasp_slips[target] -= 1  # the scripted fault: the fingers do not hold
    else:
        house.hold(target, sim.robot_id, body.body, body.tool_link())
    move_arm(sim, lifted)
    sim.tick(24)
    risen = house.position(target)[2] - z
    if risen < LIFT_CHECK:
        house.release(target)
        _fingers(sim, opening)
        _arm_back(sim, safe)
        sim.tick(60)
        return SkillStatus.FAILED, f"{said} slipped out of the gripper"
    _arm_back(sim, safe)
    sim.holding[gripper] = target
    return SkillStatus.SUCCEEDED, f"picked up {_name(sim, target)} from {place}"


def _safe_pose(
    sim: Sim, xy: tuple[float, float], low: float, finger_yaw: float | None = None
) -> ArmPose | None:
    """Return the pose with the tool high over a spot, clear of what stands around it.

    The tool goes SAFE_HEIGHT above ``low`` (the object's bottom, or the tool's height
    when a held object touches down) if the arm reaches, else lower; None if the arm
    cannot get over the spot at all.
    """
    for clearance in (SAFE_HEIGHT, 0.3, 0.25, 0.2, 0.15):
        pose = sim.body.solve((xy[0], xy[1], low + clearance), finger_yaw)
        if pose is not None:
            return pose
    return None


def _arm_out(sim: Sim, safe: ArmPose) -> None:
    """Raise the arm over the base, then swing it over the spot: nothing is swept."""
    _up_over_base(sim)
    move_arm(sim, safe)


def _arm_back(sim: Sim, safe: ArmPose) -> None:
    """Lift the tool over the spot, raise it over the base and fold the arm away."""
    move_arm(sim, safe)
    _tuck(sim)


def _up_over_base(sim: Sim) -> None:
    """Fold the arm up where it points, then turn it, high over the base.

    Turned while it unfolds, the arm swings out wide on its way from the carrying pose
    (rear left) to the front: it swept the cokes off the cupboard beside the robot.
    """
    up = sim.body.solve(sim.body.to_world(RAISED))
    if up is None:
        return
    move_arm(sim, (sim.body.arm[0], *up[1:]))
    move_arm(sim, up)


def _tuck(sim: Sim) -> None:
    """Raise the arm over the base, turn it folded up, then lower it to the carrying pose."""
    tuck = sim.body.tuck_pose()
    up = sim.body.solve(sim.body.to_world(RAISED))
    if up is not None:
        move_arm(sim, up)
        move_arm(sim, (tuck[0], *up[1:]))
    move_arm(sim, tuck)


def putdown(sim: Sim, step: Step) -> Result:
    """putdown(O, L, G): put the object in gripper G on place L."""
    if len(step.args) != 3:
        return SkillStatus.REFUSED, "putdown takes an object, a place and a gripper"
    object_id, place, gripper = step.args
    refused = (
        _check_gripper(sim, gripper, want_empty=False)
        or _check_held(sim, step, gripper)
        or _check_near(sim, place)
    )
    if refused:
        return SkillStatus.REFUSED, refused
    item = sim.world.furniture_by_id(place)
    if item is None or not item.placement:
        return SkillStatus.REFUSED, f"nothing can be put on {place}"
    held = sim.holding[gripper]
    thing = sim.house.things[held]
    spot = _free_spot_in_reach(sim, place, max(thing.half_size[:2]))
    if spot is None:
        return SkillStatus.FAILED, f"no free space on {place} within reach"
    body = sim.body
    tool_now = body.tool_position()
    drop = sim.house.position(held)[2] - tool_now[2]  # the object's centre below the tool
    tool_z = item.size[2] + thing.half_size[2] + 0.005 - drop
    above, at = body.solve((spot[0], spot[1], tool_z + PRE_GRASP)), body.solve((*spot, tool_z))
    safe = _safe_pose(sim, spot, tool_z)
    if above is None or at is None or safe is None:
        return SkillStatus.FAILED, f"the free space on {place} is out of the arm's reach"
    _arm_out(sim, safe)
    move_arm(sim, above)
    move_arm(sim, at)
    sim.house.release(held)
    _fingers(sim, sim.body.fingers + RELEASE_OPENING)  # wide open would hit neighbours
    sim.tick(60)
    move_arm(sim, above)
    _arm_back(sim, safe)
    del sim.holding[gripper]
    if sim.house.resting_on(held) != place:
        return SkillStatus.FAILED, f"{object_id} did not stay on {place}"
    survey(sim, place)
    return SkillStatus.SUCCEEDED, f"put {_name(sim, held)} on {place}"


def _free_spot_in_reach(sim: Sim, place: str, radius: float) -> tuple[float, float] | None:
    side = sim.side
    if side is None:
        return None
    rx, ry, _ = sim.body.pose
    here = ry if side.axis == 0 else rx
    occupied = [
        (sim.house.position(t)[:2], max(sim.house.things[t].half_size)) for t in sim.house.on(place)
    ]
    low, high = side.span
    for offset in (0.0, 0.12, -0.12, 0.24, -0.24, 0.36, -0.36):
        along = here + offset
        if not low + radius + 0.02 <= along <= high - radius - 0.02:
            continue
        for depth in (0.15, 0.25, 0.08):
            spot = side.point(along, -max(depth, radius + 0.02))
            if all(math.dist(spot, p) > radius + r + 0.02 for p, r in occupied):
                return spot
    return None


def give(sim: Sim, step: Step) -> Result:
    """give(O, H, G): hand the object in gripper G to person H."""
    if len(step.args) != 3:
        return SkillStatus.REFUSED, "give takes an object, a person and a gripper"
    object_id, person, gripper = step.args
    refused = _check_gripper(sim, gripper, want_empty=False) or _check_held(sim, step, gripper)
    if refused:
        return SkillStatus.REFUSED, refused
    thing = sim.house.things.get(person)
    if thing is None or thing.kind != "person":
        return SkillStatus.REFUSED, f"{person!r} is no person in the house"
    px, py, _ = sim.house.position(person)
    rx, ry, _ = sim.body.pose
    if math.dist((px, py), (rx, ry)) > 1.3:
        return SkillStatus.REFUSED, f"the robot is not next to {person}"
    body = sim.body
    shoulder = body.to_world((0.12, 0.0, 0.95))
    heading = math.atan2(py - shoulder[1], px - shoulder[0])
    reach = min(0.55, math.dist((px, py), shoulder[:2]) - 0.25)
    hand = (shoulder[0] + reach * math.cos(heading), shoulder[1] + reach * math.sin(heading), 1.0)
    out = body.solve(hand)
    if out is None:
        return SkillStatus.FAILED, f"{person} is out of the arm's reach"
    held = sim.holding[gripper]
    # up over the base, then down to the hand from above it: nothing beside is swept
    over = body.solve(_above(hand))
    _up_over_base(sim)
    for pose in (over, out):
        if pose is not None:
            move_arm(sim, pose)
    sim.house.hold(held, person, thing.body, -1)
    _fingers(sim, FINGER_OPEN)
    sim.tick(30)
    if over is not None:
        move_arm(sim, over)
    _tuck(sim)
    del sim.holding[gripper]
    if sim.house.things[held].held_by != person:
        return SkillStatus.FAILED, f"{person} did not take {object_id}"
    return SkillStatus.SUCCEEDED, f"gave {_name(sim, held)} to {person}"


def _above(point: Vec3) -> Vec3:
    """Return the point SAFE_HEIGHT over ``point``: the arm comes down to it from there."""
    return (point[0], point[1], point[2] + SAFE_HEIGHT)


def move_arm(sim: Sim, pose: ArmPose) -> None:
    """Move the arm to a pose in joint space at JOINT_SPEED, stepping the physics."""
    start = sim.body.arm
    delta = max(abs(b - a) for a, b in zip(start, pose, strict=True))
    ticks = max(1, math.ceil(delta / (JOINT_SPEED * TIME_STEP)))
    for k in range(1, ticks + 1):
        t = k / ticks
        s0, s1, s2, s3, s4 = (a + (b - a) * t for a, b in zip(start, pose, strict=True))
        sim.body.set_arm((s0, s1, s2, s3, s4))
        sim.tick()


def _fingers(sim: Sim, opening: float) -> None:
    start = sim.body.fingers
    ticks = max(1, math.ceil(abs(opening - start) / (0.2 * TIME_STEP)))
    for k in range(1, ticks + 1):
        sim.body.set_fingers(start + (opening - start) * k / ticks)
        sim.tick()


def _close_on(sim: Sim, target: int) -> bool:
    """Close the fingers until both touch the target; return False if they close on air."""
    body = sim.body
    left, right = body.finger_links()
    opening = body.fingers
    while opening > 0.0:
        opening = max(0.0, opening - 0.002)
        body.set_fingers(opening)
        sim.tick()
        if body.touching(target, left) and body.touching(target, right):
            return True
    return False


def _check_gripper(sim: Sim, gripper: str, *, want_empty: bool) -> str | None:
    if gripper not in sim.grippers:
        return f"{gripper!r} is no gripper of the robot ({', '.join(sim.grippers)})"
    held = sim.holding.get(gripper)
    if want_empty and held is not None:
        return f"{gripper} already holds {sim.house.things[held].label}"
    if not want_empty and held is None:
        return f"{gripper} is empty"
    return None


def _check_held(sim: Sim, step: Step, gripper: str) -> str | None:
    held = sim.holding[gripper]
    object_id = step.args[0]
    ref = describe(sim, step, object_id)
    label = sim.house.things[held].label
    if held == object_id or (ref is not None and ref.label == label):
        return None
    return f"{gripper} holds {label}, not {object_id}"


def _check_near(sim: Sim, place: str) -> str | None:
    if sim.world.furniture_by_id(place) is None:
        return f"{place!r} is no furniture of this house"
    if sim.near != place:
        return f"the robot is at {sim.near or sim.room}, not at {place}"
    return None


def _name(sim: Sim, thing_id: str) -> str:
    thing = sim.house.things[thing_id]
    spec = thing.spec
    words = [getattr(spec, "size", None), getattr(spec, "colour", None), thing.label]
    return "the " + " ".join(w for w in words if w)
