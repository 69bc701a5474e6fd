"""The initial state of a planning problem (paper section VI, Algorithm 1).

Only what the goal needs goes in: every room, door and piece of furniture, the robot,
and the people and objects the goal is about; the thousands of other objects in the
house cost one dictionary look-up each. Where the goal wants more instances of a type
than the robot knows of, assumed instances are added (ids minted like ``coke_a1``,
only in this problem: the executive decides what reaches the KB), inheriting the
type's facts, the goal's constraints and the frame's assumption. A thing with no known
or assumed place gets a guessed assumption at the likeliest place not yet searched.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

from asp.actions import ROBOT, Assumed, Atom, Kind
from asp.goals import Condition, Goal, PlaceHint, Wanted
from asp.places import likely_places
from asp.prune import prune
from asp.view import KnowledgeView
from kb.facts import Fact, Pred
from kb.snapshot import Assumption, Entity, KnowledgeSnapshot, Source

_WHERE = (Pred.IS_PLACED, Pred.IS_HELD, Pred.IN_HAND)
_OWN_FACTS = (
    Pred.IS_PLACED,
    Pred.IS_HELD,
    Pred.IN_HAND,
    Pred.IN_ROOM,
    Pred.GRASPABLE,
    Pred.COLOUR,
    Pred.SIZE,
    Pred.OWNER,
)


@dataclass(frozen=True)
class Requirement:
    """At the end, at least ``count`` of ``candidates`` hold (one goal row)."""

    key: str
    count: int
    candidates: frozenset[Atom]

    def __post_init__(self) -> None:
        if self.count < 1:
            raise ValueError("a requirement needs a count of at least 1")

    def met(self, state: frozenset[Atom]) -> bool:
        return len(self.candidates & state) >= self.count


@dataclass(frozen=True)
class Problem:
    """A planning problem: typed ids, the initial state S0 and the goal rows."""

    domains: Mapping[Kind, tuple[str, ...]]
    init: frozenset[Atom]
    requirements: tuple[Requirement, ...]
    goal: Goal
    instances: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    """Wanted key -> the ids (known or assumed) that may serve it."""
    assumed: tuple[Entity, ...] = ()
    """Instances that exist only in this problem (Algorithm 1)."""
    new_assumptions: tuple[Assumption, ...] = ()
    """Assumptions made for this problem (from the frames or guessed)."""
    types: Mapping[str, str] = field(default_factory=dict)
    """id -> type for every id in the problem."""
    labels: Mapping[str, str] = field(default_factory=dict)
    """id -> how to name it to a person ("Mary", "the kitchen table")."""
    searched: frozenset[str] = frozenset()
    twins: tuple[tuple[str, str], ...] = ()
    """Pairs of assumed instances no one can tell apart (same batch, same place)."""

    def __post_init__(self) -> None:
        if not self.requirements:
            raise ValueError("a problem needs at least one goal requirement")

    def goal_met(self, state: frozenset[Atom]) -> bool:
        return all(r.met(state) for r in self.requirements)

    def ids(self) -> tuple[str, ...]:
        return tuple(sorted({i for ids in self.domains.values() for i in ids}))


def build_problem(
    goal: Goal,
    snapshot: KnowledgeSnapshot,
    *,
    everything: bool = False,
    view: KnowledgeView | None = None,
) -> Problem:
    """Return the problem of reaching ``goal`` from ``snapshot`` (Algorithm 1).

    With ``everything`` all objects and people go in, not only those the goal needs:
    the problem a planner without Algorithm 1 would get (benchmarks, PDDL export).
    """
    return _Builder(view if view is not None else KnowledgeView(snapshot), goal).build(everything)


class _Builder:
    def __init__(self, view: KnowledgeView, goal: Goal) -> None:
        self.view = view
        self.goal = goal
        self.init: set[Atom] = set()
        self.objects: dict[str, None] = {}
        self.people: dict[str, None] = {}
        self.assumed: list[Entity] = []
        self.new_assumptions: list[Assumption] = []
        self.types: dict[str, str] = {ROBOT: "robot"}
        self.twins: list[tuple[str, str]] = []
        self.placed_by_hint: set[str] = set()
        """Instances a group took from where the command said: not for the others."""

    def build(self, everything: bool) -> Problem:
        self.add_house()
        instances: dict[str, tuple[str, ...]] = {}
        # Things said where they are first: "bring me the cup from the dining table and
        # put the other one in the cupboard" -- the other one is not that cup.
        groups = sorted(self.groups(), key=lambda g: not self.hint_places(g[0].key))
        for group in groups:
            ids = self.instances_for(group)
            if self.hint_places(group[0].key) and group[0].entity is None:
                self.placed_by_hint.update(ids)
            for wanted in group:
                instances[wanted.key] = ids
        for ids in instances.values():
            for thing in ids:
                if self.view.is_a(thing, "human"):
                    self.add_person(thing)
        # (a person passed on the way too: "go to James, then come back here")
        for condition in (*self.goal.conditions, *self.goal.waypoints):
            if condition.target is not None and self.view.is_a(condition.target, "human"):
                self.add_person(condition.target)
        self.add_held_objects()
        if everything:
            self.add_everything()
        requirements = tuple(
            self.requirement(c, instances[c.subject]) for c in self.goal.conditions
        )
        init, domains = frozenset(self.init), self.domains()
        if not everything:
            # (the rooms on the way stay)
            goal_rows = [*(r.candidates for r in requirements), self.goal.waypoint_facts()]
            init, domains = prune(init, domains, goal_rows)
        return Problem(
            domains=MappingProxyType(domains),
            init=init,
            requirements=requirements,
            goal=self.goal,
            instances=MappingProxyType(instances),
            assumed=tuple(self.assumed),
            new_assumptions=tuple(self.new_assumptions),
            types=MappingProxyType(self.types),
            labels=MappingProxyType({i: self.view.label(i) for i in self.types}),
            searched=self.view.snapshot.searched,
            twins=tuple(self.twins),
        )

    # -- the house: rooms, doors, furniture, the robot -------------------------------

    def add_house(self) -> None:
        view = self.view
        for door in view.doors():
            self.init.add(door)
            self.init.add(Fact(Pred.DOOR, (door.args[0], door.args[2], door.args[1])))
        for fact in view.believed_of(Pred.OPEN):
            self.init.add(fact)
        for furniture in view.furniture():
            self.init.update(view.believed(Pred.IN_ROOM, furniture))
            self.init.update(view.believed(Pred.PLACEMENT, furniture))
        for pred in (Pred.IN_ROOM, Pred.IS_NEAR):
            self.init.update(view.believed(pred, ROBOT))
        self.init.update(view.believed_of(Pred.EMPTY))
        for entity in (*view.of_type("room"), *view.of_type("furniture")):
            self.types[entity.id] = entity.type

    def add_held_objects(self) -> None:
        for fact in self.view.believed_of(Pred.IN_HAND):
            self.add_object(str(fact.args[0]))

    def add_everything(self) -> None:
        for entity in self.view.of_type("object"):
            self.add_object(entity.id)
        for entity in self.view.of_type("human"):
            self.add_person(entity.id)

    def domains(self) -> dict[Kind, tuple[str, ...]]:
        view = self.view
        furniture = view.furniture()
        people = tuple(self.people)
        return {
            Kind.ROOM: view.rooms(),
            Kind.DOOR: tuple(e.id for e in view.of_type("door")),
            Kind.FURNITURE: furniture,
            Kind.PLACE: furniture + people,
            Kind.HUMAN: people,
            Kind.OBJECT: tuple(self.objects),
            Kind.GRIPPER: view.grippers(),
        }

    # -- objects: known instances, then assumed ones (Algorithm 1, lines 4-18) -------

    def groups(self) -> list[list[Wanted]]:
        """Return the wanted things in groups that draw on the same instances."""
        groups: dict[tuple[object, ...], list[Wanted]] = {}
        for wanted in self.goal.wanted:
            hint = self.hint_places(wanted.key)
            group_key = (wanted.entity, wanted.type, wanted.constraints, hint)
            groups.setdefault(group_key if wanted.entity is None else (wanted.key,), []).append(
                wanted
            )
        return list(groups.values())

    def hint_places(self, key: str) -> tuple[str, ...]:
        """Return the places of the frame's assumption not yet searched (may be empty)."""
        hint: PlaceHint | None = next((h for h in self.goal.assumptions if h.subject == key), None)
        if hint is None:
            return ()
        return tuple(p for p in hint.places if p not in self.view.snapshot.searched)

    def instances_for(self, group: list[Wanted]) -> tuple[str, ...]:
        first = group[0]
        if first.entity == ROBOT:
            return (ROBOT,)
        if first.entity is not None:
            self.types[first.entity] = first.type
            if self.view.is_a(first.entity, "human"):
                return (first.entity,)
            self.add_object(first.entity, self.hint_places(first.key))
            return (first.entity,)
        hint = self.hint_places(first.key)
        known = [e.id for e in self.view.of_type(first.type) if first.fits(e.id, self.view)]
        if not hint:
            known = [k for k in known if k not in self.placed_by_hint]
        if hint:
            # The user said where to look: known instances elsewhere wait until the
            # hinted places are searched (scenario 2).
            known = [k for k in known if self.place_of(k) in hint]
        needed = sum(w.count for w in group)
        place = (hint or self.guesses(first.type))[:1]
        usable = self.unowned_first(
            [k for k in known if self.usable(k)], first, needed, place, hinted=bool(hint)
        )
        for thing in usable:
            self.add_object(thing)
        minted = [self.mint(first, place[0]) for _ in range(needed - len(usable)) if place]
        self.twins += zip(minted, minted[1:], strict=False)
        return tuple(usable + minted)

    def place_of(self, thing: str) -> str | None:
        places = self.view.believed(Pred.IS_PLACED, thing) or self.view.assumed(
            Pred.IS_PLACED, thing
        )
        return str(places[0].args[1]) if places else None

    def usable(self, thing: str) -> bool:
        """Return False for things out of reach: held by someone, or where we looked."""
        held = self.view.believed(Pred.IS_HELD, thing)
        if held and held[0].args[1] != ROBOT and not self.goal_holder(str(held[0].args[1])):
            return False
        place = self.place_of(thing)
        if place is None:
            return bool(held) or bool(self.guesses(self.types.get(thing, "object")))
        believed_there = bool(self.view.believed(Pred.IS_PLACED, thing))
        return believed_there or place not in self.view.snapshot.searched

    def unowned_first(
        self,
        usable: list[str],
        wanted: Wanted,
        needed: int,
        place: tuple[str, ...],
        hinted: bool = False,
    ) -> list[str]:
        """Leave out someone's own things for a request that names no owner ("bring me a
        book" is not Mary's book), unless nothing else is known and nowhere is left to
        look; what the recipient owns is theirs to have. "The book on the desk" is the one
        known there, whoever's it is."""
        if any(pred is Pred.OWNER for pred, _ in wanted.constraints):
            return usable
        if wanted.definite and hinted and usable:
            return usable
        free = [k for k in usable if not self.owned_by_another(k)]
        return free if place or len(free) >= needed else usable

    def owned_by_another(self, thing: str) -> bool:
        """Return True if ``thing`` belongs (believed or told) to someone not receiving it."""
        owners = self.view.believed(Pred.OWNER, thing) + self.view.assumed(Pred.OWNER, thing)
        return any(not self.goal_holder(str(f.args[1])) for f in owners)

    def goal_holder(self, person: str) -> bool:
        return any(c.target == person and c.pred is Pred.IS_HELD for c in self.goal.conditions)

    def guesses(self, type_name: str) -> tuple[str, ...]:
        return likely_places(self.view, type_name) if type_name in self.view.snapshot.types else ()

    def room_guesses(self, thing: str) -> tuple[str, ...]:
        """Return the likeliest places in the room a thing is told to be in ("try the
        bedroom"): the room narrows the guess; once all of it is searched, it does not."""
        rooms = self.view.assumed(Pred.IN_ROOM, thing)
        if not rooms:
            return ()
        type_name = self.types.get(thing, "object")
        return likely_places(self.view, type_name, room=str(rooms[0].args[1]))

    def mint(self, wanted: Wanted, place: str) -> str:
        """Add an assumed instance of ``wanted`` at ``place`` (Algorithm 1, 9-16)."""
        n = 1
        while (
            f"{wanted.type}_a{n}" in self.view.snapshot.entities
            or f"{wanted.type}_a{n}" in self.types
        ):
            n += 1
        thing = f"{wanted.type}_a{n}"
        self.assumed.append(Entity(thing, wanted.type, assumed=True))
        self.types[thing] = wanted.type
        self.objects[thing] = None
        self.init.update(self.type_facts(wanted.type, thing))
        self.init.update(Fact(pred, (thing, value)) for pred, value in wanted.constraints)
        self.assume(
            Fact(Pred.IS_PLACED, (thing, place)),
            Source.GOAL if self.hint_places(wanted.key) else Source.GUESSED,
        )
        return thing

    def type_facts(self, type_name: str, thing: str) -> Iterable[Fact]:
        """Return the facts instances of the type have (graspable unless none is)."""
        peers = [e.id for e in self.view.of_type(type_name) if not e.assumed]
        if not peers or any(self.view.believed(Pred.GRASPABLE, p) for p in peers):
            yield Fact(Pred.GRASPABLE, (thing,))

    def add_object(self, thing: str, hint: tuple[str, ...] = ()) -> None:
        if thing in self.objects:
            return
        self.objects[thing] = None
        entity = self.view.entity(thing)
        if entity is not None:
            self.types[thing] = entity.type
        for pred in _OWN_FACTS:
            self.init.update(self.view.believed(pred, thing))
            self.init.update(Assumed(f) for f in self.view.assumed(pred, thing))
        somewhere = any(self.view.believed(p, thing) for p in _WHERE)
        if not somewhere and not self.view.assumed(Pred.IS_PLACED, thing):
            places = (
                hint or self.room_guesses(thing) or self.guesses(self.types.get(thing, "object"))
            )
            if places:
                source = Source.GOAL if hint else Source.GUESSED
                self.assume(Fact(Pred.IS_PLACED, (thing, places[0])), source)
        for fact in self.view.believed(Pred.IS_PLACED, thing):
            self.add_room_of(thing, str(fact.args[1]))

    def add_room_of(self, thing: str, furniture: str) -> None:
        room = self.view.room_of(furniture)
        if room is not None and not self.view.believed(Pred.IN_ROOM, thing):
            self.init.add(Fact(Pred.IN_ROOM, (thing, room)))

    def assume(self, fact: Fact, source: Source) -> None:
        self.init.add(Assumed(fact))
        self.new_assumptions.append(Assumption(fact, source))

    # -- people ----------------------------------------------------------------------

    def add_person(self, person: str) -> None:
        if person in self.people:
            return
        self.people[person] = None
        entity = self.view.entity(person)
        self.types[person] = entity.type if entity is not None else "human"
        near = self.view.believed(Pred.IS_NEAR, person)
        hint = self.hint_places(person)
        if hint and not any(f.args[1] in hint for f in near):
            # "Find Mary in the kitchen": what the person says of someone's whereabouts
            # outranks an older sighting (the paper tries the user's information first).
            self.assume(Fact(Pred.IS_NEAR, (person, hint[0])), Source.GOAL)
            return
        self.init.update(near)
        self.init.update(self.view.believed(Pred.IN_ROOM, person))
        for fact in near:
            self.add_room_of(person, str(fact.args[1]))
        told_near = [
            f
            for f in self.view.assumed(Pred.IS_NEAR, person)
            if f.args[1] not in self.view.snapshot.searched
        ]
        self.init.update(Assumed(f) for f in told_near)
        if near or told_near:
            return
        rooms = self.view.believed(Pred.IN_ROOM, person) or self.view.assumed(Pred.IN_ROOM, person)
        room = str(rooms[0].args[1]) if rooms else None
        self.init.update(Assumed(f) for f in self.view.assumed(Pred.IN_ROOM, person))
        places = likely_places(self.view, "human", room=room, people=True)
        if not places and room is not None:
            places = likely_places(self.view, "human", people=True)
        if places:
            self.assume(Fact(Pred.IS_NEAR, (person, places[0])), Source.GUESSED)

    # -- the goal rows ---------------------------------------------------------------

    def requirement(self, condition: Condition, ids: tuple[str, ...]) -> Requirement:
        wanted = self.goal.wanted_by_key(condition.subject)
        if condition.target is not None:
            targets: tuple[str, ...] = (condition.target,)
        elif condition.within is not None:
            targets = self.view.in_room(condition.within)
        else:
            targets = self.view.furniture()
        candidates = frozenset(
            Fact(condition.pred, (thing, target)) for thing in ids for target in targets
        )
        return Requirement(condition.subject, wanted.count, candidates)
