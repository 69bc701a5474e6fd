"""The simulation itself: one physics connection, the house, the robot, the clock.

``Sim.execute(step)`` runs one plan action in the calling thread (sim/robot.py puts it
behind a worker thread or a child process). Everything the skills do goes through
``tick``, which steps the physics, keeps observations flowing while the robot moves,
hands scene frames to the sink and cuts a skill off when it is stopped or times out.
"""

from __future__ import annotations

import dataclasses
import math
import sys
import traceback
from collections import deque
from collections.abc import Callable
from typing import Any, Protocol

import pybullet as pb
from pybullet_utils import bullet_client

from kb.robot import Observation, SkillOutcome, SkillStatus, Step
from kb.worldspec import ObjectSpec, WorldSpec
from sim import layout
from sim.body import RobotBody, urdf_path
from sim.house import House
from sim.layout import Side, SimError
from sim.navgrid import NavGrid
from sim.perception import Camera, Look, within_search_range
from sim.scene import FrameSink, HouseScene, SceneFrame
from sim.script import Do, Event, Script, When
from sim.skill_api import SkillTable
from sim.truth import TrueThing, Truth

TIME_STEP = 1.0 / 120.0
OBSERVE_PERIOD = 0.5
"""Sim seconds between glances of the head camera while the robot moves."""
FRAME_PERIOD = 0.1
"""Sim seconds between scene frames handed to the sink."""

ObservationSink = Callable[[Observation], None]


class StopFlag(Protocol):
    """A threading.Event or a multiprocessing one: set to stop the running step."""

    def is_set(self) -> bool: ...


class Interrupted(Exception):
    """Raised inside a skill by tick() when the step is stopped or runs out of time."""

    def __init__(self, status: SkillStatus, reason: str) -> None:
        super().__init__(reason)
        self.status = status
        self.reason = reason


class Sim:
    """A simulated house with one robot in it, driven one step at a time."""

    def __init__(
        self,
        world: WorldSpec,
        script: Script | None = None,
        *,
        skills: SkillTable,
        frame_sink: FrameSink | None = None,
        observation_sink: ObservationSink | None = None,
        gui: bool = False,
    ) -> None:
        """Build the house; an ``observation_sink`` gets observations instead of observe().

        ``skills`` run the steps (sim/skills.py has the paper's); an action not in it is
        refused."""
        self.world = world
        self.skills = skills
        self.script = script or Script()
        self.frame_sink = frame_sink
        self.observation_sink = observation_sink
        self.client: Any = bullet_client.BulletClient(connection_mode=pb.GUI if gui else pb.DIRECT)
        try:
            self._setup()
        except Exception:
            self.client.disconnect()
            raise

    def _setup(self) -> None:
        world = self.world
        for obj in world.truth.objects:
            if obj.held_by == world.truth.robot.id:
                raise SimError(f"{obj.id}: a robot that starts holding something is not supported")
        self.client.setGravity(0, 0, -9.81)
        self.client.setTimeStep(TIME_STEP)
        self.house = House(self.client, world)
        for door_id in sorted(self.script.blocked_doors()):
            self.house.block(door_id)
        self.grid = NavGrid(world)
        spec = world.truth.robot
        self.robot_id = spec.id
        self.grippers = spec.grippers
        self.room = spec.room
        self.near: str | None = None
        self.side: Side | None = None
        self.holding: dict[str, str] = {}
        self.body = RobotBody(self.client, self._start_pose())
        self.camera = Camera(self.client, self.house)
        self.time = 0.0
        self.steps = 0
        self.action = ""
        self.grasp_slips = {o.id: self.script.grasp_failures(o.id) for o in world.truth.objects}
        self.fired: set[int] = set()
        self.object_specs = {o.id: o for o in world.truth.objects}
        """Every object the world ever had, by world id, so a step may name a gone one."""
        self.pending: deque[Observation] = deque()
        self._step_observations: list[Observation] = []
        self._stop: StopFlag | None = None
        self._deadline = math.inf
        self._next_frame = 0.0
        self._next_glance = 0.0
        self._glanced: set[str] = set()
        """Places a glance saw whole during this step: the next glances look elsewhere."""
        self.moving = False
        for index, event in self.script.changes():
            if event.trigger.when is When.START:
                self._fire(index, event)
        self.client.stepSimulation()
        self.settle(0.3)
        self.near = spec.near
        self.emit_frame()

    def _start_pose(self) -> tuple[float, float, float]:
        spec = self.world.truth.robot
        room = self.world.room(spec.room)
        if room is None:
            raise SimError(f"the robot starts in {spec.room!r}, which is no room")
        item = None if spec.near is None else self.world.furniture_by_id(spec.near)
        if item is not None:
            for side in layout.sides_of(self.world, item):
                x, y, yaw = layout.approach_pose(side)
                if self.free_here((x, y), (spec.room,)):
                    self.side = side
                    return (x, y, yaw)
        if spec.near in self.house.things:
            px, py, _ = self.house.position(spec.near)
            for k in range(16):
                angle = k * math.pi / 8
                x, y = px + 0.75 * math.cos(angle), py + 0.75 * math.sin(angle)
                if self.free_here((x, y), (spec.room,)):
                    return (x, y, angle + math.pi)
        spot = self.grid.nearest_free(room.centre, (spec.room,), within=3.0)
        if spot is None:
            raise SimError(f"no free floor in {spec.room} for the robot to start on")
        return (spot[0], spot[1], 0.0)

    def free_here(self, point: tuple[float, float], rooms: tuple[str, ...]) -> bool:
        return self.nav_grid().free(point, rooms)

    def nav_grid(self) -> NavGrid:
        """Return the grid with today's closed doors and people (blocks stay unknown)."""
        people = [
            self.house.position(t.id)[:2] for t in self.house.things.values() if t.kind == "person"
        ]
        closed = [d for d, is_open in self.house.door_open.items() if not is_open]
        return self.grid.with_obstacles(closed, people)

    # -- running steps ----------------------------------------------------------------

    def execute(self, step: Step, timeout_s: float, stop: StopFlag | None = None) -> SkillOutcome:
        """Run one step; never raises for a bad step (it is REFUSED with the reason)."""
        start = self.time
        self.steps += 1
        self.action = f"{step.action}({', '.join(step.args)})"
        self._stop, self._deadline = stop, self.time + timeout_s
        self._step_observations = []
        self._glanced = set()
        try:
            for index, event in self.script.changes():
                if event.trigger.when is When.STEP and event.trigger.step == self.steps:
                    self._fire(index, event)
            skill = self.skills.get(step.action)
            if skill is None:
                status, reason = SkillStatus.REFUSED, f"no skill for action {step.action!r}"
            else:
                status, reason = skill(self, step)
        except Interrupted as cut:
            status, reason = cut.status, cut.reason
            self.moving = False
        except Exception as error:  # a bug in a skill must not take the executive down
            traceback.print_exc(file=sys.stderr)
            status, reason = SkillStatus.FAILED, f"the simulator failed: {error!r}"
            self.moving = False
        finally:
            self._stop, self._deadline = None, math.inf
        self.action = ""
        self.emit_frame()
        return SkillOutcome(step, status, reason, tuple(self._step_observations), self.time - start)

    def observe(self) -> tuple[Observation, ...]:
        """Return the observations made since the last call."""
        out = []
        # popleft is atomic, so another thread may drain while this one records.
        while self.pending:
            out.append(self.pending.popleft())
        return tuple(out)

    def tick(self, n: int = 1) -> None:
        """Step the physics n times; raise Interrupted when stopped or out of time."""
        for _ in range(n):
            if self._stop is not None and self._stop.is_set():
                raise Interrupted(SkillStatus.STOPPED, f"{self.action} was stopped")
            if self.time >= self._deadline:
                raise Interrupted(SkillStatus.TIMEOUT, f"{self.action} ran out of time")
            self.client.stepSimulation()
            self.time += TIME_STEP
            if self.moving and self.time >= self._next_glance:
                self._next_glance = self.time + OBSERVE_PERIOD
                self.glance()
            if self.time >= self._next_frame:
                self.emit_frame()

    def settle(self, seconds: float) -> None:
        """Let the physics run without the clock checks (for setup and scripted changes)."""
        for _ in range(int(seconds / TIME_STEP)):
            self.client.stepSimulation()

    # -- perception -----------------------------------------------------------------

    def glance(self) -> None:
        """Look around while moving: a cheap render so the monitor hears of changes early.

        Places whose whole top it sees count as searched, so the robot learns that
        something is gone from a place it drives past before a later step goes there.
        """
        look = self.camera.look(
            self.body.point_head(target := self._glance_target()), target, self.room
        )
        self._glanced.update(look.searched)
        self.record(look)

    def _glance_target(self) -> tuple[float, float, float]:
        """Return the top of the nearest place in search range not yet seen whole, or ahead.

        The head pans while the base drives: looking only ahead, the robot would see
        a place's whole top in passing almost never, as it drives past beside it.
        """
        x, y, yaw = self.body.pose
        head = self.body.to_world((-0.05, 0.0, 1.4))
        near = [
            (math.dist(head[:2], item.at), item.id)
            for item in self.world.furniture_in(self.room)
            if item.placement and item.id not in self._glanced and within_search_range(item, head)
        ]
        if near:
            item = self.world.furniture_by_id(min(near)[1])
            assert item is not None
            return (item.at[0], item.at[1], item.size[2])
        return (x + 2.0 * math.cos(yaw), y + 2.0 * math.sin(yaw), 0.6)

    def record(self, look: Look, *, searched_places: tuple[str, ...] | None = None) -> Observation:
        """Turn a look into an Observation, keep it for observe() and the step's outcome."""
        places = look.searched if searched_places is None else searched_places
        observation = Observation(
            time=round(self.time, 4),
            robot_room=self.room,
            robot_near=self.near,
            holding=tuple(
                self.house.things[o].label
                for _, o in sorted(self.holding.items())
                if o in self.house.things
            ),
            detections=look.detections,
            searched=places,
            doors=look.doors,
        )
        if self.observation_sink is not None:
            self.observation_sink(observation)
        else:
            self.pending.append(observation)
        self._step_observations.append(observation)
        self.emit_frame(look)
        return observation

    def emit_frame(self, look: Look | None = None) -> None:
        self._next_frame = self.time + FRAME_PERIOD
        if self.frame_sink is None:
            return
        frame = SceneFrame(
            time=round(self.time, 4),
            step=self.steps,
            action=self.action,
            robot_pose=self.body.pose,
            arm_points=self.body.arm_points(),
            things=self.house.poses(),
            doors=self.house.door_boxes(),
            shot=None if look is None else look.shot,
            joints=self.body.joint_values(),
        )
        try:
            self.frame_sink(frame)
        except Exception:  # a broken viewer must not stop the robot: drop it, say so
            traceback.print_exc(file=sys.stderr)
            print("semplan sim: the frame sink failed; no more frames", file=sys.stderr)
            self.frame_sink = None

    def scene(self) -> HouseScene:
        return dataclasses.replace(self.house.scene(), robot_urdf=urdf_path())

    # -- scripted changes --------------------------------------------------------------

    def arrived(self, place: str) -> None:
        """Fire the events waiting for the robot to arrive at a place."""
        for index, event in self.script.changes():
            if event.trigger.when is When.ARRIVE and event.trigger.place == place:
                self._fire(index, event)

    def _fire(self, index: int, event: Event) -> None:
        if index in self.fired:
            return
        self.fired.add(index)
        house = self.house
        if event.do is Do.ADD:
            if event.new_person is not None:
                house.add_person(event.new_person)
            elif event.new_object is not None:
                house.add_object(event.new_object)
                self.object_specs[event.target] = event.new_object
                self.grasp_slips.setdefault(event.target, self.script.grasp_failures(event.target))
        elif event.target not in house.things:
            return  # gone already (removed by an earlier event): nothing left to change
        elif event.do is Do.REMOVE:
            for gripper, held in list(self.holding.items()):
                if held == event.target:
                    del self.holding[gripper]
            house.remove(event.target)
        elif event.do is Do.MOVE and event.to is not None:
            if event.is_person:
                house.move_person(event.target, event.to)
            else:
                for gripper, held in list(self.holding.items()):
                    if held == event.target:
                        del self.holding[gripper]
                house.move_object(event.target, event.to, salt=f"event{index}")
        self.settle(0.1)

    def truth(self) -> Truth:
        """Return what is really where (for transcript checks, not for the robot)."""
        things = []
        for thing in sorted(self.house.things.values(), key=lambda t: t.id):
            resting = thing.kind == "object" and thing.held_by is None
            on = self.house.resting_on(thing.id) if resting else None
            spec = thing.spec
            colour = spec.colour if isinstance(spec, ObjectSpec) else None
            size = spec.size if isinstance(spec, ObjectSpec) else None
            things.append(
                TrueThing(thing.id, thing.type, thing.kind, on, thing.held_by, colour, size)
            )
        return Truth(tuple(things), self.room, self.near)

    def close(self) -> None:
        if self.client is not None:
            self.client.disconnect()
            self.client = None
