"""A scripted stand-in for the simulated robot: a house as dictionaries, perfect eyes.

Entering a room the robot sees every piece of furniture in it whole (so it can notice
a problem with a later step before it gets there); standing at furniture it sees what
is on it. Faults are scripted: grasps that slip, objects taken away when the robot
arrives somewhere, a skill that hangs until stop().
"""

from __future__ import annotations

import threading
from dataclasses import dataclass, field

from kb.robot import Detection, Observation, SkillOutcome, SkillStatus, Step
from kb.worldspec import WorldSpec


@dataclass
class Thing:
    id: str
    type: str
    label: str
    on: str | None
    size: str | None = None
    colour: str | None = None


@dataclass
class FakeRobot:
    world: WorldSpec
    fail_grasps: dict[str, int] = field(default_factory=dict)
    """Truth id -> how many grasps of it slip."""
    remove_on_arrival: dict[str, list[str]] = field(default_factory=dict)
    """Place (furniture or room) -> truth ids that vanish when the robot gets there."""
    hang_on: str | None = None
    """An action that never finishes by itself."""
    blocked: set[str] = field(default_factory=set)
    """Doors something stands in."""
    executed: list[Step] = field(default_factory=list)

    def __post_init__(self) -> None:
        robot = self.world.truth.robot
        self.room = robot.room
        self.near: str | None = robot.near
        self.holding: dict[str, Thing] = {}
        self.things = {
            o.id: Thing(o.id, o.type, o.perception_label, o.on, o.size, o.colour)
            for o in self.world.truth.objects
        }
        self.clock = 0.0
        self.stopped = threading.Event()
        self.furniture_room = {f.id: f.room for f in self.world.furniture}

    # -- the protocol -----------------------------------------------------------------

    def execute(self, step: Step, timeout_s: float) -> SkillOutcome:
        self.executed.append(step)
        self.stopped.clear()
        if step.action == self.hang_on:
            self.stopped.wait(30.0)
            return SkillOutcome(step, SkillStatus.STOPPED, "stopped")
        handler = getattr(self, "_" + step.action.lower())
        status, reason, searched = handler(step)
        return SkillOutcome(step, status, reason, (self._observe(searched),), 0.01)

    def observe(self) -> tuple[Observation, ...]:
        return ()

    def stop(self) -> None:
        self.stopped.set()

    def close(self) -> None:
        pass

    # -- skills -----------------------------------------------------------------------

    Result = tuple[SkillStatus, str, tuple[str, ...]]

    def _movein(self, step: Step) -> Result:
        if step.args[2] in self.blocked:
            return SkillStatus.FAILED, f"{step.args[2]} is blocked", ()
        self.room, self.near = step.args[0], None
        self._arrive(self.room)
        furniture = tuple(f for f, r in self.furniture_room.items() if r == self.room)
        return SkillStatus.SUCCEEDED, "", furniture

    def _moveto(self, step: Step) -> Result:
        place = step.args[0]
        self.near = place
        self._arrive(place)
        return SkillStatus.SUCCEEDED, "", (place,) if place in self.furniture_room else ()

    def _pickup(self, step: Step) -> Result:
        ref, place, gripper = step.refs[0], step.args[1], step.args[2]
        thing = self._find(ref.label, place, ref.size)
        if thing is None:
            return SkillStatus.FAILED, f"there is no {ref.label} on the {place}", (place,)
        if self.fail_grasps.get(thing.id, 0) > 0:
            self.fail_grasps[thing.id] -= 1
            return SkillStatus.FAILED, "the grasp slipped", (place,)
        thing.on = None
        self.holding[gripper] = thing
        return SkillStatus.SUCCEEDED, "", (place,)

    def _findobj(self, step: Step) -> Result:
        ref, place = step.refs[0], step.args[1]
        if self._find(ref.label, place, ref.size) is None:
            return SkillStatus.FAILED, f"no {ref.label} on the {place}", (place,)
        return SkillStatus.SUCCEEDED, "", (place,)

    def _give(self, step: Step) -> Result:
        gripper = step.args[2]
        if gripper not in self.holding:
            return SkillStatus.REFUSED, "nothing in the hand", ()
        del self.holding[gripper]
        return SkillStatus.SUCCEEDED, "", ()

    # -- helpers ----------------------------------------------------------------------

    def _arrive(self, place: str) -> None:
        for thing_id in self.remove_on_arrival.pop(place, []):
            self.things.pop(thing_id, None)

    def _find(self, label: str, place: str, size: str | None) -> Thing | None:
        for thing in self.things.values():
            if thing.on == place and thing.label == label and (size is None or size == thing.size):
                return thing
        return next((t for t in self.things.values() if t.on == place and t.label == label), None)

    def _observe(self, searched: tuple[str, ...]) -> Observation:
        self.clock += 1.0
        detections = tuple(
            Detection(t.label, t.type, self.room, on=t.on, size=t.size, colour=t.colour)
            for t in self.things.values()
            if t.on in searched
        )
        held = tuple(t.label for t in self.holding.values())
        return Observation(self.clock, self.room, self.near, held, detections, searched)
