"""Goal generation from action frames (paper section IV-C, Table II).

    get(A,O,F,T)   -> in(O,A)   assuming in(O,F)   (with a goal T: in(O,T))
    give(A,O,F,T)  -> in(O,T)                      (T defaults to the speaker)
    bring(A,O,F,T) -> get + give: in(O,T)   assuming in(O,F)
    move(A,O,F,T)  -> in(A,T)
    find(A,O,F,T)  -> in(O,F)   assuming in(O,F)
    put(A,O,F,T)   -> in(O,T) on furniture T

``in`` becomes isHeld / isPlaced / isNear / inRoom by the categories of its arguments.
An object word stands for ``count`` instances of its type that meet its modifiers
(colour, size, owner): "give Mary two apples" is at least 2 of { isHeld(X,mary) :
apple(X) }. Several frames make one goal; a later frame about the same word refines an
earlier get or find ("grasp a cup ... give it to Mary").
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field, replace

from asp.places import likely_places
from asp.view import KnowledgeView
from kb.facts import Fact, Pred
from kb.frames import ROBOT, SPEAKER, Action, Attr, Frame
from kb.snapshot import KnowledgeSnapshot

MAX_COUNT = 10
"""The most things one task may ask for, all counts of a command together. The robot
carries one thing at a time, so each is a trip of its own: ten make a plan of about
70 steps (80 is the planner's horizon), found in 1-10 s on the default house."""


def _too_many(total: int) -> str:
    return (
        f"that is {total} things; I carry one at a time, so I take at most {MAX_COUNT} in"
        " one task. Ask me for fewer, then for the rest"
    )


class GoalError(ValueError):
    """A command that cannot become a goal; the message is for a person.

    ``candidates`` lists the ids to choose from when the command is ambiguous.
    """

    def __init__(self, message: str, candidates: Iterable[str] = ()) -> None:
        super().__init__(message)
        self.candidates = tuple(candidates)


_FETCHING = (Action.GET, Action.BRING, Action.FIND, Action.PUT)
"""Acts on a thing that a move just before them sends the robot to look for there."""


@dataclass(frozen=True)
class Wanted:
    """What an object word stands for: ``count`` instances of ``type`` that meet
    ``constraints`` (pred, value) such as (colour, red), or the one ``entity``."""

    key: str
    type: str
    count: int = 1
    entity: str | None = None
    constraints: tuple[tuple[Pred, str], ...] = ()
    definite: bool = False
    """Said with "the" ("the red book"): the known thing meant, not one more of its kind."""

    def __post_init__(self) -> None:
        if self.count < 1:
            raise GoalError(f"a count of {self.count} is not one I can plan for")
        if self.entity is not None and self.count != 1:
            raise GoalError(f"there is only one {self.entity.replace('_', ' ')}")

    @property
    def word(self) -> str:
        return (self.entity or self.type).replace("_", " ")

    def fits(self, thing: str, view: KnowledgeView) -> bool:
        """Return True if ``thing`` is known to have every quality asked (colour, size,
        owner): one of the instances that may serve this want."""
        return all(view.known(Fact(pred, (thing, value))) for pred, value in self.constraints)


@dataclass(frozen=True)
class Condition:
    """pred(X, target) for the instances X of the Wanted ``subject``; a None target
    means any furniture ("find the remote": it is somewhere the robot has seen it)."""

    pred: Pred
    subject: str
    target: str | None
    within: str | None = None
    """With no target: the room the place must be in ("find a cup in the kitchen")."""


@dataclass(frozen=True)
class PlaceHint:
    """The assumption of a frame: the subject is at one of ``places``, best first."""

    subject: str
    places: tuple[str, ...]
    room: str | None = None
    """The room a vague source named ("from the kitchen"), for explanations."""


@dataclass(frozen=True)
class Goal:
    """A conjunctive goal: the things wanted, what must hold of them, and hints."""

    wanted: tuple[Wanted, ...]
    conditions: tuple[Condition, ...]
    assumptions: tuple[PlaceHint, ...] = ()
    speaker: str | None = field(default=None, compare=False)
    order: tuple[tuple[str, str], ...] = ()
    """(first, then): the condition of subject ``first`` holds before that of ``then``
    does, as the person said ("give me the water, then the apple")."""
    waypoints: tuple[Condition, ...] = ()
    """Where the robot goes on the way, in turn, before it ends where its own condition
    says: "go to the kitchen, then come back to me" passes the kitchen (each holds at
    some step, after the one before; none need hold at the end)."""
    stages: tuple[int, ...] = ()
    """How many "then"s came before each condition, then each waypoint, was said (empty:
    all at once). A waypoint is passed after the conditions said before it hold and
    before those said after it do: "take the remote to Mary, then come back to me,
    then put a cup on my desk" passes Jamie between the two."""

    def __post_init__(self) -> None:
        keys = [w.key for w in self.wanted]
        if len(set(keys)) != len(keys):
            raise GoalError("the same thing is wanted twice")
        subjects = [c.subject for c in self.conditions] + [h.subject for h in self.assumptions]
        subjects += [key for pair in self.order for key in pair]
        for subject in subjects:
            if subject not in keys:
                raise GoalError(f"nothing is wanted under the name {subject!r}")
        if not self.conditions:
            raise GoalError("there is nothing to do")
        if any(w.subject != ROBOT or w.target is None for w in self.waypoints):
            raise GoalError("only the robot passes places on its way")
        if self.stages and len(self.stages) != len(self.conditions) + len(self.waypoints):
            raise GoalError("every condition and waypoint needs the stage it was said in")
        ends = any(c.subject == ROBOT for c in self.conditions)
        if not ends and any(not self.around_waypoint(v)[1] for v in range(len(self.waypoints))):
            raise GoalError("a way through places needs a place where the robot ends")
        total = sum(w.count for w in self.wanted)
        if total > MAX_COUNT:
            raise GoalError(_too_many(total))

    def wanted_by_key(self, key: str) -> Wanted:
        return next(w for w in self.wanted if w.key == key)

    def around_waypoint(self, number: int) -> tuple[tuple[str, ...], tuple[str, ...]]:
        """Return the subjects of the conditions said before waypoint ``number`` (from
        0), which hold when the robot passes it, and of those said after it, which
        hold only once it has. Where the robot itself ends is neither: that comes after
        every waypoint anyway."""
        if not self.stages:
            return (), ()
        stage = self.stages[len(self.conditions) + number]
        said = [(c.subject, s) for c, s in zip(self.conditions, self.stages, strict=False)
                if c.subject != ROBOT]
        return (tuple(k for k, s in said if s < stage), tuple(k for k, s in said if s > stage))

    def waypoint_facts(self) -> tuple[Fact, ...]:
        """Return the facts of the waypoints, in turn (inRoom(robot, kitchen))."""
        return tuple(Fact(w.pred, (ROBOT, w.target or "")) for w in self.waypoints)

    def past_waypoint(self, state: Iterable[object], met: Iterable[str] = ()) -> Goal:
        """Return the goal without its next waypoint if ``state`` (facts) has the robot
        there and the conditions said before it hold (``met``: their subjects): one
        waypoint a step, as the robot passes them in turn."""
        if not self.waypoints or self.waypoint_facts()[0] not in set(state):
            return self
        if not set(self.around_waypoint(0)[0]) <= set(met):
            return self  # not passed yet: "give Mary the remote, then come back to me"
        stages = self.stages
        if stages:
            stages = stages[: len(self.conditions)] + stages[len(self.conditions) + 1 :]
        return replace(self, waypoints=self.waypoints[1:], stages=stages)


def make_goal(
    frames: Iterable[Frame], snapshot: KnowledgeSnapshot, view: KnowledgeView | None = None
) -> Goal:
    """Return the goal of ``frames``; GoalError says what is wrong with them."""
    builder = _GoalBuilder(view if view is not None else KnowledgeView(snapshot))
    frames = tuple(frames)
    if not frames:
        raise GoalError("there is nothing to do: the command has no action")
    # "don't bring me a coke, bring me a pepsi": the pepsi is the task
    wanted = [f for f in frames if not _refused(f)] or frames[:1]
    for frame in wanted:
        builder.add(frame)
    return builder.goal()


def _refused(frame: Frame) -> bool:
    """Return True for a frame whose thing the user asked not to have."""
    return frame.object is not None and any(
        m.attr is Attr.NEGATION and m.value is True for m in frame.modifiers_of(frame.object)
    )


class _GoalBuilder:
    def __init__(self, view: KnowledgeView) -> None:
        self.view = view
        self.wanted: dict[str, Wanted] = {}
        self.conditions: dict[str, Condition] = {}
        self.hints: dict[str, PlaceHint] = {}
        self.refinable: dict[str, str] = {}  # frame word -> key of an open get/find
        self.delivered: dict[str, str] = {}  # frame word -> key of its latest delivery
        self.robot_room: str | None = None  # last move target, hint for later gets
        self.stage = 0  # how many "then"s the frames so far said
        self.stage_of: dict[str, int] = {}  # delivery key -> the stage it was said in
        self.said_in: dict[str, int] = {}  # condition key -> the stage it was said in
        self.waypoints: list[tuple[Condition, int]] = []  # earlier moves, and their stages
        self.fetched_at: dict[str, Condition] = {}  # get key -> the move said to get it

    def goal(self) -> Goal:
        self.merge_alike()
        stages = [self.said_in.get(k, 0) for k in self.conditions]
        # a waypoint leads somewhere: to where the robot ends, or to a stage said after it
        way = [(w, s) for w, s in self.waypoints
               if (ROBOT in self.conditions or any(later > s for later in stages))
               and not self._only_to_fetch(w)]
        wanted = [w for k, w in self.wanted.items()
                  if k in self.conditions or (k == ROBOT and way)]
        self.check_one_end_per_thing(wanted)
        self.check_hands(wanted)
        return Goal(
            wanted=tuple(wanted),
            conditions=tuple(self.conditions.values()),
            assumptions=tuple(h for k, h in self.hints.items() if k in self.conditions),
            speaker=self.view.snapshot.speaker,
            order=self.order(),
            waypoints=tuple(w for w, _ in way),
            stages=(*stages, *(s for _, s in way)) if way else (),
        )

    def _only_to_fetch(self, way: Condition) -> bool:
        """Return True for a move said to get a thing that is then taken elsewhere ("go
        there and get it, then bring it to me"): where to get it, no place to pass."""
        return any(move is way and (c := self.conditions.get(key)) is not None
                   and c.target != ROBOT for key, move in self.fetched_at.items())

    def merge_alike(self) -> None:
        """Count as one the wants of the same kind of thing to the same end ("put three
        apples on the table", then "two more"): five apples there, not two goals that
        three apples already meet."""
        first: dict[tuple[object, ...], str] = {}
        for key, condition in list(self.conditions.items()):
            wanted = self.wanted[key]
            if wanted.entity is not None or condition.target in (None, ROBOT):
                continue
            alike = (wanted.type, wanted.constraints, condition.pred, condition.target)
            if alike not in first:
                first[alike] = key
                continue
            kept = first[alike]
            self.wanted[kept] = replace(
                self.wanted[kept], count=self.wanted[kept].count + wanted.count
            )
            del self.conditions[key]
            self.hints.pop(key, None)
            self.said_in[kept] = min(self.said_in.get(kept, 0), self.said_in.pop(key, 0))
            if key in self.stage_of:
                self.stage_of[kept] = min(self.stage_of[kept], self.stage_of.pop(key))

    def order(self) -> tuple[tuple[str, str], ...]:
        """Return the (first, then) pairs of the conditions said in different stages.

        Only conditions that stay met once met are ordered: a thing handed over or put
        down stays there. Where the robot itself ends up is met last anyway, and a
        person found is met again wherever the robot meets them, so neither is.
        """
        lasting = [
            key for key, condition in self.conditions.items()
            if key in self.stage_of and condition.target not in (None, ROBOT)
        ]
        return tuple(
            (first, then)
            for first in lasting
            for then in lasting
            if self.stage_of[first] < self.stage_of[then]
        )

    def check_hands(self, wanted: list[Wanted]) -> None:
        """Raise GoalError when the robot is to end up holding more than it has hands:
        said at once in the person's words, not found by a search of every horizon."""
        held = sum(
            w.count
            for w in wanted
            if (c := self.conditions.get(w.key)) is not None
            and c.pred is Pred.IS_HELD and c.target == ROBOT
        )
        hands = len(self.view.grippers()) or 1
        if held > hands:
            have, most = ("one hand", "one thing") if hands == 1 else (
                f"{hands} hands", f"{hands} things"
            )
            raise GoalError(
                f"I have {have}, so I can hold only {most} at a time, not {held}; "
                "I can bring them to you one by one"
            )

    def check_one_end_per_thing(self, wanted: list[Wanted]) -> None:
        """Raise GoalError when frames want one named thing in two places at the end."""
        ends: dict[str, Condition] = {}
        for item in wanted:
            if item.entity is None or item.entity == ROBOT:
                continue
            condition = self.conditions[item.key]
            other = ends.setdefault(item.entity, condition)
            if (other.pred, other.target) != (condition.pred, condition.target):
                places = self.view.labels(t for t in (other.target, condition.target) if t)
                name = self.view.label(item.entity)
                raise GoalError(f"{name} cannot end up with both {places}")

    def add(self, frame: Frame) -> None:
        if frame.then and self.conditions:
            self.stage += 1
        if frame.action is not Action.FIND:  # "look for Alex at the bed": at either bed
            self.check_said_as_kind(frame, frame.goal)
        if self.resolve(frame.actor) != ROBOT:
            raise GoalError("I can only plan what I do myself, not what others do")
        if frame.action is Action.MOVE:
            self.add_move(frame)
            return
        if frame.object is None:
            raise GoalError(f"what should I {frame.action.value}? The command names nothing")
        if frame.action is not Action.GET or frame.goal is not None:
            self.end_the_way()
        if frame.action is Action.FIND and self._is_person(frame.object):
            self.add_find_person(frame)
            return
        if frame.action is Action.FIND and self._word(frame) in self.delivered:
            # "bring it here when you find it": what is brought is found on the way
            key = self.delivered[self._word(frame)]
            if frame.source is not None:
                self.hints[key] = self.hint(key, frame.source)
            return
        key, fresh = self.key_for(frame)
        if fresh:
            self.wanted[key] = self.make_wanted(frame, key)
        move = self.conditions.get(ROBOT)
        if frame.action is Action.GET and frame.goal is None and move is not None:
            self.fetched_at[key] = move  # "go there and get it"
        self.add_condition(frame, key)
        if frame.source is not None:
            self.hints[key] = self.hint(key, frame.source)
        elif fresh and frame.action in _FETCHING and self.robot_room:
            # "go to the kitchen and bring me a coke" (or "look for a bowl", "pick up a
            # bowl, put it on the table"): look in the kitchen first.
            self.hints[key] = self.hint(key, self.robot_room, vague_only=True)
        if fresh:
            self.check_one_meant(frame, key)

    def check_said_as_kind(self, frame: Frame, name: str | None) -> None:
        """Raise the question which one where a slot names a piece of furniture by its
        kind, which is also that piece's name ("the bed" of the bed and the guest bed):
        said with an article, the kind is meant (the piece itself carries none)."""
        if name is None or name not in self.view.snapshot.entities:
            return
        if name not in self.view.snapshot.types or not any(
            m.of == name and m.attr is Attr.DETERMINER for m in frame.modifiers
        ):
            return
        options = [e.id for e in self.view.of_type(name)]
        if len(options) > 1:
            raise GoalError(
                f"which {name.replace('_', ' ')}: {self.view.labels(options, 'or')}?", options)

    def end_the_way(self) -> None:
        """Take the moves before a task that ends elsewhere: "go to the kitchen and
        bring me a coke" only says where to look (kept in robot_room), and so do the
        moves before it in the same stage; a move said before a "then" is a place the
        robot passes first ("go to the kitchen, then find James")."""
        end = self.conditions.pop(ROBOT, None)
        if end is not None:
            self.waypoints.append((end, self.said_in.pop(ROBOT, 0)))
        self.waypoints = [(w, s) for w, s in self.waypoints if s < self.stage]

    def add_condition(self, frame: Frame, key: str) -> None:
        self.said_in[key] = self.stage
        action = frame.action
        if action is Action.FIND:
            # "go to the kitchen and look for a cup": where it went is where it looks
            place, room = self.search_area(
                frame.source if frame.source is not None else self.robot_room
            )
            self.conditions[key] = Condition(Pred.IS_PLACED, key, place, within=room)
            self.refinable[self._word(frame)] = key
            return
        if action is Action.GET and frame.goal is None:
            self.conditions[key] = Condition(Pred.IS_HELD, key, ROBOT)
            self.refinable[self._word(frame)] = key
            return
        if action is Action.PUT and frame.goal is None:
            raise GoalError(f"where should I put the {self.wanted[key].word}?")
        target = self.resolve(frame.goal or SPEAKER)
        self.conditions[key] = self.delivery(key, target)
        self.stage_of[key] = self.stage
        self.refinable.pop(self._word(frame), None)
        self.delivered[self._word(frame)] = key

    def delivery(self, key: str, target: str) -> Condition:
        """Return in(O, T) for an object O, by the category of T."""
        if target == ROBOT:
            return Condition(Pred.IS_HELD, key, ROBOT)
        if self.view.is_a(target, "human"):
            return Condition(Pred.IS_HELD, key, target)
        if self.view.is_a(target, "room"):
            return Condition(Pred.IN_ROOM, key, target)
        if self.view.is_a(target, "furniture") and not self.view.is_a(target, "door"):
            if not self.view.is_placement(target):
                raise GoalError(f"I cannot put things on {self.view.label(target)}")
            return Condition(Pred.IS_PLACED, key, target)
        raise GoalError(f"I cannot take anything to {self.view.label(target)}")

    def add_move(self, frame: Frame) -> None:
        if frame.goal is None:
            raise GoalError("where should I go? The command names no place")
        target = self.resolve(frame.goal)
        if self.view.is_a(target, "room"):
            pred = Pred.IN_ROOM
            self.robot_room = target
        elif self.view.is_a(target, "human") or (
            self.view.is_a(target, "furniture") and not self.view.is_a(target, "door")
        ):
            pred = Pred.IS_NEAR
            self.robot_room = self.view.room_of(target)
        else:
            raise GoalError(f"I cannot go to {self.view.label(target)}")
        self.wanted[ROBOT] = Wanted(ROBOT, "robot", entity=ROBOT)
        # A later move makes the earlier one a place on the way ("go to the kitchen,
        # then come back to me"); where the robot ends up is the last one's.
        earlier = self.conditions.pop(ROBOT, None)
        stage = self.said_in.pop(ROBOT, self.stage)
        if earlier is not None and earlier.target not in (None, target):
            self.waypoints.append((earlier, stage))
        self.conditions[ROBOT] = Condition(pred, ROBOT, target)
        self.said_in[ROBOT] = self.stage

    def add_find_person(self, frame: Frame) -> None:
        person = self.entity(frame.object or "", "human")
        key = person
        self.wanted[key] = Wanted(key, self._type_of(person), entity=person)
        self.said_in[key] = self.stage
        # Found anywhere is found: where the person was said to be is only where to look
        # first (the person may have moved on; the robot cannot move them there).
        self.conditions[key] = Condition(Pred.IS_NEAR, key, None)
        if frame.source is None:
            return
        place, room = self.search_area(frame.source)
        if place is not None:
            self.hints[key] = PlaceHint(key, (place,))
        elif room is not None:
            places = likely_places(self.view, "human", room=room, people=True)
            self.hints[key] = PlaceHint(key, places, room=room)

    def check_one_meant(self, frame: Frame, key: str) -> None:
        """Raise GoalError (with the candidates) when "the book" fits several known books:
        the person means one, and only they know which. ("a book" is any; where the
        robot knows none, it assumes one and looks, Algorithm 1.) Things in people's
        hands are theirs, not candidates; a place said narrows them ("from the desk")."""
        wanted = self.wanted[key]
        word = frame.object or ""
        definite = any(
            m.attr is Attr.DETERMINER and m.value == "definite" for m in frame.modifiers_of(word)
        )
        if not definite or wanted.entity is not None or wanted.count != 1:
            return
        fits = [
            e.id for e in self.view.of_type(wanted.type)
            if wanted.fits(e.id, self.view) and not self._someones(e.id)
        ]
        hint = self.hints.get(key)
        if hint is not None and (hint.places or hint.room):
            fits = [t for t in fits if self._at_any(t, hint)]
            if len(fits) == 1:  # "the book on the desk": the one known book there
                self.wanted[key] = replace(wanted, entity=fits[0])
                return
        if len(fits) > 1:
            raise GoalError(f"which {wanted.word}: {self.view.labels(fits, 'or')}?", fits)

    def _someones(self, thing: str) -> bool:
        """Return True for a thing a person holds (theirs, not one meant)."""
        return any(f.args[1] != ROBOT for f in self.view.believed(Pred.IS_HELD, thing))

    def _at_any(self, thing: str, hint: PlaceHint) -> bool:
        placed = [f.args[1] for f in self.view.believed(Pred.IS_PLACED, thing)]
        placed += [f.args[1] for f in self.view.assumed(Pred.IS_PLACED, thing)]
        return any(p in hint.places or self.view.room_of(str(p)) == hint.room for p in placed)

    def key_for(self, frame: Frame) -> tuple[str, bool]:
        """Return (key, fresh): the key of an open get/find of the same word, or a new one."""
        word = self._word(frame)
        open_key = self.refinable.get(word)
        if open_key is not None and not self._another_of_its_kind(frame, open_key):
            return open_key, False
        into_room = self._taken_to_the_room_of(frame, word)
        if into_room is not None:
            return into_room, False
        key, n = word, 1
        while key in self.wanted:
            n += 1
            key = f"{word}_{n}"
        return key, True

    def _taken_to_the_room_of(self, frame: Frame, word: str) -> str | None:
        """Return the key of a thing just taken to a room that this frame puts on
        furniture of that room ("take it to the guest room and put it on the bed
        there": on the guest bed, which is in the guest room); None otherwise."""
        key = self.delivered.get(word)
        if frame.action is not Action.PUT or frame.goal is None or key is None:
            return None
        condition = self.conditions.get(key)
        if condition is None or condition.pred is not Pred.IN_ROOM:
            return None
        place = self.resolve(frame.goal)
        return key if self.view.room_of(place) == condition.target else None

    def _another_of_its_kind(self, frame: Frame, key: str) -> bool:
        """Return True for a get or find of a thing told apart from the open one by a
        quality ("pick up the blue book and the red book"): a second thing, not the
        first said better."""
        if frame.action not in (Action.GET, Action.FIND) or key not in self.wanted:
            return False
        had = dict(self.wanted[key].constraints)
        said = dict(self.constraints(frame, frame.object or ""))
        return any(pred in had and had[pred] != value for pred, value in said.items())

    def make_wanted(self, frame: Frame, key: str) -> Wanted:
        word = frame.object or ""
        name = self.resolve(word)
        mods = frame.modifiers_of(word)
        if any(m.attr is Attr.NEGATION and m.value is True for m in mods):
            raise GoalError(f"you asked for no {word.replace('_', ' ')}: there is nothing to do")
        counts = {m.value for m in mods if m.attr is Attr.NUMBER}
        if len(counts) > 1:
            raise GoalError(
                f"the command asks for {' and '.join(map(str, sorted(counts, key=str)))} of {word}"
            )
        count = int(next(iter(counts))) if counts else 1
        if count == 0:
            raise GoalError(f"you asked for zero {word.replace('_', ' ')}: there is nothing to do")
        if count < 0:
            raise GoalError(f"{count} is not a number of things")
        if name in self.view.snapshot.entities:
            if not self.view.is_a(name, "object"):
                raise GoalError(f"I cannot carry {self.view.label(name)}")
            if count != 1:
                raise GoalError(f"there is only one {name.replace('_', ' ')}")
            return Wanted(key, self._type_of(name), entity=name)
        if self.view.snapshot.types.top(name) != "object":
            raise GoalError(f"I cannot carry a {word.replace('_', ' ')}")
        definite = any(m.attr is Attr.DETERMINER and m.value == "definite" for m in mods)
        wanted = Wanted(key, name, count=count, constraints=self.constraints(frame, word),
                        definite=definite)
        if not counts and any(m.attr is Attr.DETERMINER and m.value == "all" for m in mods):
            # "put all the books on the desk": every one the robot knows of, one by one
            known = [e.id for e in self.view.of_type(name)
                     if wanted.fits(e.id, self.view) and not self._someones(e.id)]
            wanted = replace(wanted, count=max(1, min(len(known), MAX_COUNT)))
        return wanted

    def constraints(self, frame: Frame, word: str) -> tuple[tuple[Pred, str], ...]:
        found: dict[Pred, str] = {}
        for modifier in frame.modifiers_of(word):
            pred = {Attr.COLOUR: Pred.COLOUR, Attr.SIZE: Pred.SIZE, Attr.OWNER: Pred.OWNER}.get(
                modifier.attr
            )
            if pred is None:
                continue
            value = str(modifier.value)
            if pred is Pred.OWNER:
                value = self.entity(value, "human")
            if found.get(pred, value) != value:
                raise GoalError(f"the {word} cannot be both {found[pred]} and {value}")
            found[pred] = value
        for modifier in frame.modifiers:
            if modifier.of not in self._words(frame):
                raise GoalError(
                    f"'{modifier.value}' is about {modifier.of}, which the command does not mention"
                )
        return tuple(sorted(found.items()))

    def hint(self, key: str, source: str, vague_only: bool = False) -> PlaceHint:
        """Return where to look for ``key``: the furniture named, or those of a room."""
        place = self.resolve(source)
        wanted = self.wanted[key]
        if self.view.is_a(place, "room"):
            return PlaceHint(key, likely_places(self.view, wanted.type, room=place), room=place)
        if vague_only:
            return PlaceHint(key, ())
        return PlaceHint(key, (self.place(source),))

    def search_area(self, source: str | None) -> tuple[str | None, str | None]:
        """Return (furniture, room) of where a find looks: one piece of furniture, all of
        a room ("find a cup in the kitchen"), or anywhere (None, None)."""
        if source is None:
            return None, None
        resolved = self.resolve(source)
        if resolved in self.view.snapshot.entities and self.view.is_a(resolved, "room"):
            return None, resolved
        return self.place(source), None

    def place(self, name: str) -> str:
        """Return the furniture id a source slot names (resolve asks which one)."""
        resolved = self.resolve(name)
        if resolved in self.view.snapshot.entities and self.view.is_a(resolved, "furniture"):
            return resolved
        raise GoalError(f"{self.view.label(resolved)} is not a place where things can be")

    def resolve(self, name: str) -> str:
        """Return the entity id or type a slot names; GoalError for unknown words."""
        if name == SPEAKER:
            if self.view.snapshot.speaker is None:
                raise GoalError("I don't know who is speaking")
            return self.view.snapshot.speaker
        if name == ROBOT or name in self.view.snapshot.entities:
            return name
        if name in self.view.snapshot.types:
            options = [e.id for e in self.view.of_type(name)]
            top = self.view.snapshot.types.top(name)
            if top in ("room", "furniture", "human"):
                # A place or person named by its kind must be one thing: ask if several.
                if len(options) == 1:
                    return options[0]
                if options:
                    raise GoalError(
                        f"which {name.replace('_', ' ')}: {self.view.labels(options, 'or')}?",
                        options,
                    )
            return name
        raise GoalError(f"I don't know what '{name.replace('_', ' ')}' is")

    def entity(self, name: str, top: str) -> str:
        resolved = self.resolve(name)
        if resolved not in self.view.snapshot.entities or not self.view.is_a(resolved, top):
            raise GoalError(f"I don't know a {top} called '{name.replace('_', ' ')}'")
        return resolved

    def _is_person(self, name: str) -> bool:
        resolved = self.resolve(name)
        return resolved in self.view.snapshot.entities and self.view.is_a(resolved, "human")

    def _type_of(self, entity_id: str) -> str:
        entity = self.view.entity(entity_id)
        return entity.type if entity is not None else "robot"

    @staticmethod
    def _word(frame: Frame) -> str:
        return frame.object or ""

    @staticmethod
    def _words(frame: Frame) -> set[str]:
        return {w for w in (frame.object, frame.source, frame.goal, frame.actor) if w}
