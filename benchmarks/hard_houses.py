"""Harder planning problems than houses.py's grids, generated from a seed.

A house is a random tree of rooms with a few shortcut doors; some doors are closed
(the robot may open them), some rooms are bare corridors, every other room has three
placements named by kind (``table_r3``, ``shelf_r3``, ...). The robot has one to three
grippers. The goal mixes one to six of give (one thing or two), bring, put (on a
table in another room), go and find, each about things known or only assumed; up to
5,000 distractor objects fill the placements. The same seed gives the same problem.
"""

from __future__ import annotations

import random
from dataclasses import dataclass
from types import MappingProxyType

from kb.facts import Fact
from kb.frames import Action, Attr, Frame, Modifier
from kb.snapshot import Belief, Entity, KnowledgeSnapshot

SIZES = (5, 10, 20, 40)
OBJECTS = (10, 100, 1000, 5000)
GOAL_COUNTS = (1, 2, 3, 4, 5, 6)
PLACEMENT_KINDS = ("table", "cupboard", "shelf", "counter", "sofa", "desk", "bed", "chair")
FILLER_TYPES = ("book", "toy", "remote", "sponge", "soap", "spoon", "fork", "cereal")
# Disjoint from the filler: what a goal wants is only among the things the goal is about.
WANTED_KINDS = ("coke", "beer", "juice", "water", "milk", "apple", "orange", "banana",
                "cup", "mug", "bowl", "plate", "pear", "lemon")
PEOPLE = ("jamie", "mary", "james", "alex", "lisa", "john")
GRIPPERS = ("left", "right", "third")
GOAL_KINDS = ("give", "give_two", "bring", "put", "go", "find")


@dataclass(frozen=True)
class HardProblem:
    """One generated problem: the house as the robot knows it, and the frames."""

    seed: int
    rooms: int
    objects: int
    grippers: int
    assumed: bool
    goals: tuple[str, ...]
    closed_doors: int
    snapshot: KnowledgeSnapshot
    frames: tuple[Frame, ...]

    def label(self) -> dict[str, object]:
        return {
            "seed": self.seed,
            "rooms": self.rooms,
            "objects": self.objects,
            "grippers": self.grippers,
            "assumed": self.assumed,
            "goals": list(self.goals),
            "closed_doors": self.closed_doors,
        }


def spec(seed: int) -> tuple[int, int, int]:
    """Return (rooms, objects, goal count) of ``seed``: every 24 seeds in a row cover
    each size with each goal count once; the objects are drawn."""
    rng = random.Random(seed * 7919 + 1)
    return SIZES[seed % 4], rng.choice(OBJECTS), GOAL_COUNTS[(seed // 4) % 6]


def make_problem(seed: int, max_objects: int | None = None) -> HardProblem:
    """Return the problem of ``seed`` (objects capped at ``max_objects``)."""
    rooms, objects, goal_count = spec(seed)
    if max_objects is not None:
        objects = min(objects, max_objects)
    rng = random.Random(seed)
    grippers = rng.choice((1, 2, 2, 3))
    assumed = rng.random() < 0.5
    return _Generator(rng, seed, rooms, objects, grippers, assumed).build(goal_count)


class _Generator:
    def __init__(
        self, rng: random.Random, seed: int, rooms: int, objects: int, grippers: int,
        assumed: bool,
    ) -> None:
        self.rng = rng
        self.seed = seed
        self.rooms = rooms
        self.objects = objects
        self.grippers = grippers
        self.assumed = assumed
        self.entities: dict[str, Entity] = {"robot": Entity("robot", "robot")}
        self.beliefs: list[Fact] = []
        self.placements: dict[str, list[str]] = {}  # room -> its placements
        self.closed = 0
        self.unlocated: set[str] = set()

    def build(self, goal_count: int) -> HardProblem:
        self.add_rooms()
        self.add_doors()
        self.add_robot_and_people()
        self.add_filler()
        frames, goals = self.add_goals(goal_count)
        snapshot = KnowledgeSnapshot(
            entities=MappingProxyType(self.entities),
            beliefs=frozenset(Belief(f, 0.0) for f in self.beliefs),
            assumptions=frozenset(),
            speaker="jamie",
        )
        return HardProblem(
            self.seed, self.rooms, self.objects, self.grippers, self.assumed,
            tuple(goals), self.closed, snapshot, tuple(frames),
        )

    def add_rooms(self) -> None:
        # About one room in five is a corridor: a room with nothing to stand at.
        corridors = set(self.rng.sample(range(1, self.rooms), max(0, self.rooms // 5)))
        for r in range(self.rooms):
            room = f"r{r}"
            self.entities[room] = Entity(room, "room")
            if r in corridors:
                continue
            # every room with furniture has a table, so that a put may go to any room
            kinds = ["table", *self.rng.sample(PLACEMENT_KINDS[1:], 2)]
            self.placements[room] = []
            for kind in kinds:
                fid = f"{kind}_{room}"
                self.entities[fid] = Entity(fid, kind)
                self.beliefs += [Fact.of("inRoom", fid, room), Fact.of("placement", fid)]
                self.placements[room].append(fid)

    def add_doors(self) -> None:
        pairs = [(self.rng.randrange(r), r) for r in range(1, self.rooms)]  # a random tree
        joined = set(pairs)
        for _ in range(max(1, self.rooms // 8)):  # a few shortcuts
            a, b = sorted(self.rng.sample(range(self.rooms), 2))
            if (a, b) not in joined:
                joined.add((a, b))
                pairs.append((a, b))
        for a, b in pairs:
            door = f"d{a}_{b}"
            self.entities[door] = Entity(door, "door")
            self.beliefs.append(Fact.of("door", door, f"r{a}", f"r{b}"))
            if self.rng.random() < 0.8:
                self.beliefs.append(Fact.of("open", door))
            else:
                self.closed += 1

    def furnished(self) -> list[str]:
        return sorted(self.placements)

    def add_robot_and_people(self) -> None:
        start = self.rng.choice(self.furnished())
        self.beliefs += [
            Fact.of("inRoom", "robot", start),
            Fact.of("isNear", "robot", self.placements[start][0]),
        ]
        for gripper in GRIPPERS[: self.grippers]:
            self.beliefs.append(Fact.of("empty", gripper))
        for i, person in enumerate(PEOPLE):
            self.entities[person] = Entity(person, "female" if i % 2 else "male", person.title())
            # With assumptions, one person (never the speaker) is nowhere known.
            if self.assumed and i == 1:
                self.unlocated.add(person)
                continue
            room = start if i == 0 else self.rng.choice(self.furnished())
            self.beliefs += [
                Fact.of("inRoom", person, room),
                Fact.of("isNear", person, self.rng.choice(self.placements[room])),
            ]

    def add_filler(self) -> None:
        for i in range(self.objects):
            self.place_object(f"o{i}", self.rng.choice(FILLER_TYPES))

    def place_object(self, oid: str, kind: str) -> None:
        self.entities[oid] = Entity(oid, kind)
        room = self.rng.choice(self.furnished())
        self.beliefs += [
            Fact.of("isPlaced", oid, self.rng.choice(self.placements[room])),
            Fact.of("inRoom", oid, room),
            Fact.of("graspable", oid),
        ]

    def wanted(self, kinds: list[str], count: int) -> str:
        """Return a kind for a goal; known (``count`` of them placed) unless assumed."""
        kind = kinds.pop()
        if not (self.assumed and self.rng.random() < 0.5):
            for n in range(count):
                self.place_object(f"{kind}_k{n}", kind)
        return kind

    def add_goals(self, count: int) -> tuple[list[Frame], list[str]]:
        kinds = self.rng.sample(WANTED_KINDS, len(WANTED_KINDS))
        goals = [self.rng.choice(GOAL_KINDS) for _ in range(count)]
        # At most one go (a later one replaces it), and last: a delivery after it would
        # take the robot elsewhere.
        if "go" in goals:
            goals = [g for g in goals if g != "go"] + ["go"]
            goals = [g if g != "go" or i == len(goals) - 1 else "give" for i, g in enumerate(goals)]
        frames = []
        for goal in goals:
            person = self.rng.choice(PEOPLE[1:])
            if goal == "give":
                frames.append(Frame(Action.GIVE, object=self.wanted(kinds, 1), goal=person))
            elif goal == "give_two":
                kind = self.wanted(kinds, 3)
                frames.append(Frame(Action.GIVE, object=kind, goal=person,
                                    modifiers=(Modifier(Attr.NUMBER, kind, 2),)))
            elif goal == "bring":
                frames.append(Frame(Action.BRING, object=self.wanted(kinds, 1)))
            elif goal == "put":
                robot_room = next(str(f.args[1]) for f in self.beliefs
                                  if f.pred.value == "inRoom" and f.args[0] == "robot")
                rooms = [r for r in self.furnished() if r != robot_room] or self.furnished()
                table = f"table_{self.rng.choice(rooms)}"
                frames.append(Frame(Action.PUT, object=self.wanted(kinds, 1), goal=table))
            elif goal == "go":
                frames.append(Frame(Action.MOVE, goal=f"r{self.rng.randrange(self.rooms)}"))
            else:
                frames.append(self.find(kinds))
        return frames, goals

    def find(self, kinds: list[str]) -> Frame:
        """Find someone nobody has placed, or else a thing only assumed."""
        lost = sorted(self.unlocated)
        if lost:
            return Frame(Action.FIND, object=lost[0])
        kind = kinds.pop()
        return Frame(Action.FIND, object=kind)
