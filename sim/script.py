"""Scripted changes and faults, declared as data so transcripts can carry them.

An event says what changes in the world and when::

    {when: {arrive: cupboard}, do: remove, object: coke1}
    {when: {step: 3}, do: move, object: coke1, to: dining_table}
    {when: {step: 2}, do: move, person: mary, to: dining_table}   # (or object: mary)
    {when: {arrive: kitchen_table}, do: add, object: {id: beer2, type: beer, on: dining_table}}
    {do: fail_grasp, object: bowl1, times: 2}
    {do: block, door: door_study_kitchen}
    {when: {step: 4}, do: kill_sim}

``arrive`` fires when a move ends at that place (furniture, person or room); ``step``
fires before the n-th step the robot executes (1-based); no ``when`` means at the
start. fail_grasp and block are standing faults and take no ``when``. kill_sim,
freeze_sim and hang_sim are faults of the simulator itself, at the start of step n
(``when: {step: N}`` only): its process dies, stops whole, or its physics loop hangs
while the process lives on; only the child-process host (sim/process.py) plays them.
Nothing but these events and the robot's own actions changes the simulated world.
Every event is checked against the world at load time, so a script naming nothing
real never runs.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from enum import StrEnum

from kb.facts import check_id
from kb.types import TypeHierarchy
from kb.worldspec import ObjectSpec, PersonSpec, WorldSpec
from sim.layout import SimError
from sim.shapes import COLOURS, SIZE_FACTORS


class ScriptError(SimError):
    """A scripted event that is malformed or names nothing in the world."""


class Do(StrEnum):
    """What a scripted event does."""

    MOVE = "move"
    """Put an object on other furniture, or a person near other furniture."""
    REMOVE = "remove"
    """Take an object or a person out of the house."""
    ADD = "add"
    """Bring a new object or person into the house."""
    FAIL_GRASP = "fail_grasp"
    """The next ``times`` grasps of an object slip."""
    BLOCK = "block"
    """Something stands in a doorway: the robot cannot pass it."""
    KILL_SIM = "kill_sim"
    """The simulator's process is killed (as by SIGKILL or the OOM killer)."""
    FREEZE_SIM = "freeze_sim"
    """The simulator's process stops whole (as by SIGSTOP): no reply, no sign of life."""
    HANG_SIM = "hang_sim"
    """The physics loop hangs (a skill that never returns); the process still lives."""


SIM_FAULTS = frozenset({Do.KILL_SIM, Do.FREEZE_SIM, Do.HANG_SIM})
"""Faults of the simulator itself rather than of the house."""
SIMULATOR = "simulator"
"""The target of a simulator fault."""


class When(StrEnum):
    START = "start"
    ARRIVE = "arrive"
    STEP = "step"


@dataclass(frozen=True)
class Trigger:
    when: When = When.START
    place: str | None = None
    step: int | None = None

    def __post_init__(self) -> None:
        if (self.when is When.ARRIVE) != (self.place is not None):
            raise ScriptError("an `arrive` trigger needs a place, and only it has one")
        if (self.when is When.STEP) != (self.step is not None):
            raise ScriptError("a `step` trigger needs a step number, and only it has one")
        if self.step is not None and self.step < 1:
            raise ScriptError(f"steps count from 1, got {self.step}")


@dataclass(frozen=True)
class Event:
    """One scripted change; ``target`` is the object, person or door it is about."""

    do: Do
    target: str
    trigger: Trigger = Trigger()
    to: str | None = None
    times: int = 1
    new_object: ObjectSpec | None = None
    new_person: PersonSpec | None = None
    is_person: bool = False

    def __post_init__(self) -> None:
        if self.do is Do.MOVE and self.to is None:
            raise ScriptError(f"moving {self.target} needs `to`")
        if self.do is Do.ADD and (self.new_object is None) == (self.new_person is None):
            raise ScriptError(f"adding {self.target} needs exactly one object or person")
        if self.times < 1:
            raise ScriptError(f"`times` must be at least 1, got {self.times}")


@dataclass(frozen=True)
class Script:
    events: tuple[Event, ...] = ()

    def grasp_failures(self, object_id: str) -> int:
        """Return how many grasps of this world object are scripted to slip."""
        return sum(e.times for e in self.events if e.do is Do.FAIL_GRASP and e.target == object_id)

    def blocked_doors(self) -> frozenset[str]:
        return frozenset(e.target for e in self.events if e.do is Do.BLOCK)

    def sim_fault_at(self, step: int) -> Do | None:
        """Return the simulator fault scripted for the start of step ``step``, if any."""
        return next(
            (e.do for e in self.events if e.do in SIM_FAULTS and e.trigger.step == step), None
        )

    def sim_faults(self) -> tuple[Event, ...]:
        return tuple(e for e in self.events if e.do in SIM_FAULTS)

    def changes(self) -> tuple[tuple[int, Event], ...]:
        """Return the (index, event) pairs that change the world when triggered."""
        return tuple(
            (i, e) for i, e in enumerate(self.events) if e.do in (Do.MOVE, Do.REMOVE, Do.ADD)
        )


_KEYS = frozenset({"when", "do", "object", "person", "door", "to", "times"})


def load_script(items: Sequence[Mapping[str, object]] | None, world: WorldSpec) -> Script:
    """Return the script for these plain-data events, checked against the world.

    Raise ScriptError naming the event (1-based) and the problem.
    """
    objects = {o.id for o in world.truth.objects}
    people = {p.id for p in world.truth.people}
    events: list[Event] = []
    for number, item in enumerate(items or (), start=1):
        try:
            event = _read_event(item, world, objects, people)
        except (ScriptError, ValueError) as error:
            raise ScriptError(f"script event {number}: {error}") from None
        if event.do is Do.ADD:
            (people if event.is_person else objects).add(event.target)
        events.append(event)
    return Script(tuple(events))


def _read_event(
    item: Mapping[str, object], world: WorldSpec, objects: set[str], people: set[str]
) -> Event:
    if not isinstance(item, Mapping):
        raise ScriptError(f"an event is a mapping, got {item!r}")
    unknown = set(item) - _KEYS
    if unknown:
        raise ScriptError(f"unknown keys {sorted(unknown)}; keys are {sorted(_KEYS)}")
    try:
        do = Do(str(item.get("do")))
    except ValueError:
        raise ScriptError(
            f"`do` must be one of {', '.join(d.value for d in Do)}, got {item.get('do')!r}"
        ) from None
    trigger = _read_trigger(item.get("when"), world, people)
    if do in SIM_FAULTS:
        if trigger.when is not When.STEP or set(item) - {"do", "when"}:
            raise ScriptError(f"{do} takes only `when: {{step: N}}`")
        return Event(do, SIMULATOR, trigger)
    if do in (Do.FAIL_GRASP, Do.BLOCK):
        if trigger.when is not When.START:
            raise ScriptError(f"{do} is a standing fault and takes no `when`")
        if do is Do.BLOCK:
            door = _text(item, "door")
            if world.door(door) is None:
                raise ScriptError(f"no door {door!r} in the world")
            return Event(do, door)
        target = _existing(_text(item, "object"), objects, "object")
        return Event(do, target, times=_times(item.get("times", 1)))
    if do is Do.ADD:
        return _read_add(item, world, trigger, objects, people)
    is_person = "person" in item
    target = _text(item, "person" if is_person else "object")
    if is_person and target in objects and target not in people:
        raise ScriptError(f"{target!r} is a thing, not a person: write `object: {target}`")
    # `object: mary` names Mary as surely as `person: mary` does: ids are unique
    is_person = is_person or (target in people and target not in objects)
    _existing(target, people if is_person else objects, "person" if is_person else "object")
    to = None
    if do is Do.MOVE:
        to = _text(item, "to")
        _furniture(world, to, needs_placement=not is_person)
    return Event(do, target, trigger, to=to, is_person=is_person)


def _read_trigger(raw: object, world: WorldSpec, people: set[str]) -> Trigger:
    if raw is None:
        return Trigger()
    if not isinstance(raw, Mapping) or len(raw) != 1:
        raise ScriptError(f"`when` is {{arrive: PLACE}} or {{step: N}}, got {raw!r}")
    ((key, value),) = raw.items()
    if key == "arrive":
        place = str(value)
        known = {r.id for r in world.rooms} | {f.id for f in world.furniture} | people
        if place not in known:
            raise ScriptError(f"`arrive` names no room, furniture or person: {place!r}")
        return Trigger(When.ARRIVE, place=place)
    if key == "step":
        if not isinstance(value, int) or isinstance(value, bool):
            raise ScriptError(f"`step` is a whole number, got {value!r}")
        return Trigger(When.STEP, step=value)
    raise ScriptError(f"`when` is {{arrive: PLACE}} or {{step: N}}, got key {key!r}")


def _read_add(
    item: Mapping[str, object],
    world: WorldSpec,
    trigger: Trigger,
    objects: set[str],
    people: set[str],
) -> Event:
    is_person = "person" in item
    spec = item.get("person" if is_person else "object")
    if not isinstance(spec, Mapping):
        raise ScriptError("`add` takes an object: {id, type, on, ...} or a person: {id, near}")
    new_id = check_id(str(spec.get("id")))
    if new_id in objects | people or new_id in world.house_ids:
        raise ScriptError(f"{new_id!r} already exists in the world")
    if is_person:
        near = str(spec.get("near"))
        _furniture(world, near, needs_placement=False)
        gender = spec.get("gender")
        person = PersonSpec(
            new_id,
            str(spec.get("name", new_id)),
            None if gender is None else str(gender),
            world.room_of(near),
            near,
        )
        return Event(Do.ADD, new_id, trigger, new_person=person, is_person=True)
    return Event(Do.ADD, new_id, trigger, new_object=_new_object(spec, world, new_id))


def _new_object(spec: Mapping[str, object], world: WorldSpec, new_id: str) -> ObjectSpec:
    type_name = str(spec.get("type"))
    hierarchy = TypeHierarchy()
    if type_name not in hierarchy or hierarchy.top(type_name) != "object":
        raise ScriptError(f"{type_name!r} is not a known object type")
    on = str(spec.get("on"))
    _furniture(world, on, needs_placement=True)
    colour, size = spec.get("colour"), spec.get("size")
    if colour is not None and colour not in COLOURS:
        raise ScriptError(f"unknown colour {colour!r}; colours are {', '.join(COLOURS)}")
    if size is not None and size not in SIZE_FACTORS:
        raise ScriptError(f"unknown size {size!r}; sizes are {', '.join(SIZE_FACTORS)}")
    label = spec.get("label")
    owner = spec.get("owner")
    return ObjectSpec(
        new_id,
        type_name,
        on,
        None if colour is None else str(colour),
        None if size is None else str(size),
        None if owner is None else str(owner),
        None if label is None else str(label),
    )


def _text(item: Mapping[str, object], key: str) -> str:
    value = item.get(key)
    if not isinstance(value, str) or not value:
        raise ScriptError(f"`{key}` is required and must be an id")
    return value


def _existing(name: str, known: set[str], kind: str) -> str:
    if name not in known:
        raise ScriptError(f"no {kind} {name!r} in the world's truth")
    return name


def _times(raw: object) -> int:
    if not isinstance(raw, int) or isinstance(raw, bool):
        raise ScriptError(f"`times` is a whole number, got {raw!r}")
    return raw


def _furniture(world: WorldSpec, place: str, *, needs_placement: bool) -> None:
    item = world.furniture_by_id(place)
    if item is None:
        raise ScriptError(f"no furniture {place!r} in the world")
    if needs_placement and not item.placement:
        raise ScriptError(f"{place} is not a place to put things on")
