"""Skills that look: findObj(O, L) and findPerson(H, L), and the survey of a place.

Both say what is and is not at the place: the observation they record carries every
detection and, when the whole top was in view, the place as ``searched``, so the
monitor can drop what is no longer there and add what turned up.
"""

from __future__ import annotations

import math

from kb.robot import Detection, ObjectRef, SkillStatus, Step
from sim.engine import Sim

Result = tuple[SkillStatus, str]
PAN_MARGIN = 0.3
"""How far in from the ends of a long top the camera aims when it pans."""


def survey(sim: Sim, place: str) -> tuple[bool, tuple[Detection, ...]]:
    """Look over a place's top, panning along it if one view is not enough.

    Return whether all of it was in view, and the detections made.
    """
    item = sim.world.furniture_by_id(place)
    if item is None:
        return False, ()
    top = item.size[2]
    long_axis = 0 if item.size[0] >= item.size[1] else 1
    reach = max(item.size[long_axis] / 2 - PAN_MARGIN, 0.0)
    targets = [(item.at[0], item.at[1], top)]
    for sign in (-1.0, 1.0):
        if reach > 0:
            offset = [0.0, 0.0]
            offset[long_axis] = sign * reach
            targets.append((item.at[0] + offset[0], item.at[1] + offset[1], top))
    seen: set[int] = set()
    detections: dict[tuple[str, tuple[float, float, float]], Detection] = {}
    for target in targets:
        eye = sim.body.point_head(target)
        look = sim.camera.look(eye, target, sim.room, place)
        seen |= look.corners
        for d in look.detections:
            detections[(d.label, d.position)] = d
        done = len(seen) == 4
        sim.record(look, searched_places=(place,) if done else ())
        if done:
            break
    return len(seen) == 4, tuple(sorted(detections.values(), key=lambda d: (d.label, d.position)))


def describe(sim: Sim, step: Step, object_id: str) -> ObjectRef | None:
    """Return what the object argument looks like: its ref, or the sim's own object."""
    ref = step.ref(object_id)
    if ref is not None:
        return ref
    spec = sim.object_specs.get(object_id)  # removed objects are still described
    if spec is None:
        return None
    return ObjectRef(object_id, spec.perception_label, spec.size, spec.colour)


def matches(ref: ObjectRef, detection: Detection) -> bool:
    """Return True if the detection is what ``ref`` describes: by its label, or, for
    someone's thing ("Alex's cup"), by its kind and the owner perception reads on it."""
    if ref.owner is not None:
        named = detection.owner == ref.owner and ref.label in (detection.label, detection.type)
    else:
        named = detection.label == ref.label
    return (
        named
        and (ref.size is None or detection.size == ref.size)
        and (ref.colour is None or detection.colour == ref.colour)
    )


def find_obj(sim: Sim, step: Step) -> Result:
    """findObj(O, L): look at place L for object O."""
    if len(step.args) != 2:
        return SkillStatus.REFUSED, "findObj takes an object and a place"
    object_id, place = step.args
    ref = describe(sim, step, object_id)
    if ref is None:
        return SkillStatus.REFUSED, f"no description of {object_id!r} to look for"
    if sim.world.furniture_by_id(place) is None:
        return SkillStatus.REFUSED, f"{place!r} is no furniture of this house"
    if sim.near != place:
        return SkillStatus.REFUSED, f"the robot is at {sim.near or sim.room}, not at {place}"
    searched, detections = survey(sim, place)
    found = [d for d in detections if d.on == place and matches(ref, d)]
    what = _words(ref)
    if found:
        return SkillStatus.SUCCEEDED, f"found {len(found)} {what} on {place}"
    if not searched:
        return SkillStatus.FAILED, f"saw no {what} on the part of {place} in view"
    return SkillStatus.FAILED, f"no {what} on {place}"


def find_person(sim: Sim, step: Step) -> Result:
    """findPerson(H, L): look around place L for person H."""
    if len(step.args) != 2:
        return SkillStatus.REFUSED, "findPerson takes a person and a place"
    person, place = step.args
    if sim.near != place:
        return SkillStatus.REFUSED, f"the robot is at {sim.near or sim.room}, not at {place}"
    item = sim.world.furniture_by_id(place)
    if item is not None:
        centre = (item.at[0], item.at[1], 1.0)
    elif place in sim.house.things:
        x, y, _ = sim.house.position(place)
        centre = (x, y, 1.0)
    else:
        return SkillStatus.REFUSED, f"{place!r} is no furniture or person of this house"
    seen: list[Detection] = []
    rx, ry, _ = sim.body.pose
    heading = math.atan2(centre[1] - ry, centre[0] - rx)
    distance = max(math.dist((rx, ry), centre[:2]), 1.0)
    for turn in (0.0, -0.9, 0.9):
        target = (
            rx + distance * math.cos(heading + turn),
            ry + distance * math.sin(heading + turn),
            1.0,
        )
        look = sim.camera.look(sim.body.point_head(target), target, sim.room)
        sim.record(look)
        seen.extend(d for d in look.detections if d.label == person)
        if any(d.near == place or place == person for d in seen):
            return SkillStatus.SUCCEEDED, f"found {person} near {place}"
    if seen:
        return SkillStatus.FAILED, f"{person} is not near {place} but near {seen[0].near}"
    return SkillStatus.FAILED, f"{person} is not near {place}"


def _words(ref: ObjectRef) -> str:
    return " ".join(w for w in (ref.size, ref.colour, ref.label) if w)
