"""Say, in words a person reads, why a goal cannot be reached.

Relaxed reachability (computed by clingo while grounding the base program) names the
goal rows that can never hold; this module looks at what they need (an instance to
use, a place to look, a person to find, a room to get into) and names the first thing
that is missing.
"""

from __future__ import annotations

from collections.abc import Mapping

from asp.actions import ROBOT, ActionModel, Atom, Kind, fact_of
from asp.goals import Condition, Wanted
from asp.initial_state import Problem
from kb.facts import Fact, Pred


def explain_unreachable(
    problem: Problem,
    unmet: tuple[int, ...],
    reached: frozenset[Atom],
    actions: Mapping[str, ActionModel],
) -> str:
    """Return one sentence per goal row in ``unmet`` saying what is missing."""
    why = _Why(problem, reached, actions)
    sentences = dict.fromkeys(why.explain(problem.goal.conditions[k]) for k in unmet)
    return " ".join(sentences)


class _Why:
    def __init__(
        self, problem: Problem, reached: frozenset[Atom], actions: Mapping[str, ActionModel]
    ) -> None:
        self.problem = problem
        self.reached = reached
        self.actions = actions
        self.assumed_ids = {e.id for e in problem.assumed}

    def label(self, thing: str) -> str:
        if thing in self.assumed_ids:
            return f"a {self.problem.types.get(thing, 'thing').replace('_', ' ')}"
        return self.problem.labels.get(thing, thing.replace("_", " "))

    def explain(self, condition: Condition) -> str:
        wanted = self.problem.goal.wanted_by_key(condition.subject)
        things = self.problem.instances.get(condition.subject, ())
        if self.room_of(ROBOT) is None:
            return "I don't know where I am."
        if len(things) < wanted.count:
            return self.none_known(wanted, len(things))
        if condition.target is not None and condition.target != ROBOT:
            target_reason = self.unreachable_person(condition.target)
            if target_reason:
                return target_reason
        for thing in things:
            reason = self.unreachable_thing(thing)
            if reason:
                return reason
        return f"I see no way to {self.describe(condition, wanted)} from what I know."

    def none_known(self, wanted: Wanted, have: int) -> str:
        word = wanted.type.replace("_", " ")
        searched = sorted(self.problem.searched)
        if have:
            return f"I know of only {have} {word} I could use, and nowhere else to look."
        if searched:
            looked = ", ".join(self.label(s) for s in searched)
            return (
                f"I looked at {looked} and found no {word}, and I know nowhere else one might be."
            )
        return f"I know no {word} and nobody told me where one might be."

    def unreachable_person(self, person: str) -> str:
        if person not in self.problem.domains.get(Kind.HUMAN, ()):
            return ""
        places = [f for f in self.problem.init if self.about(f, Pred.IS_NEAR, person)]
        if not places:
            return f"I don't know where {self.label(person)} is."
        for fact in places:
            reason = self.unreachable_place(str(fact_of(fact).args[1]))
            if reason:
                return reason
        return ""

    def unreachable_thing(self, thing: str) -> str:
        if thing == ROBOT or thing in self.problem.domains.get(Kind.HUMAN, ()):
            return self.unreachable_person(thing) if thing != ROBOT else ""
        if Fact(Pred.GRASPABLE, (thing,)) not in self.problem.init:
            return f"I cannot pick up {self.label(thing)}."
        places = [f for f in self.problem.init if self.about(f, Pred.IS_PLACED, thing)]
        held = [f for f in self.problem.init if self.about(f, Pred.IS_HELD, thing)]
        if not places and not held:
            return f"I don't know where {self.label(thing)} is, nor where to look."
        for fact in places:
            reason = self.unreachable_place(str(fact_of(fact).args[1]))
            if reason:
                return reason
        if not self.problem.domains.get(Kind.GRIPPER):
            return "I have no gripper to carry anything with."
        return ""

    def unreachable_place(self, place: str) -> str:
        room = self.room_of(place)
        if room is None:
            return f"I don't know which room {self.label(place)} is in."
        if Fact(Pred.IN_ROOM, (ROBOT, room)) in self.reached:
            return ""
        closed = self.closed_doors_into(room)
        if closed and "openDoor" not in self.actions:
            door, other = closed[0]
            return (
                f"The door to {self.label(room)} from {self.label(other)} is closed "
                "and I cannot open it."
            )
        return f"I cannot get into {self.label(room)}."

    def closed_doors_into(self, room: str) -> list[tuple[str, str]]:
        doors = []
        for atom in self.problem.init:
            if isinstance(atom, Fact) and atom.pred is Pred.DOOR and atom.args[2] == room:
                door, other = str(atom.args[0]), str(atom.args[1])
                reached_other = Fact(Pred.IN_ROOM, (ROBOT, other)) in self.reached
                if reached_other and Fact(Pred.OPEN, (door,)) not in self.problem.init:
                    doors.append((door, other))
        return sorted(doors)

    def room_of(self, thing: str) -> str | None:
        for atom in self.problem.init:
            if isinstance(atom, Fact) and atom.pred is Pred.IN_ROOM and atom.args[0] == thing:
                return str(atom.args[1])
        return None

    @staticmethod
    def about(atom: Atom, pred: Pred, thing: str) -> bool:
        fact = fact_of(atom)
        return fact.pred is pred and fact.args[0] == thing

    def describe(self, condition: Condition, wanted: Wanted) -> str:
        what = wanted.type.replace("_", " ") if wanted.entity is None else self.label(wanted.entity)
        if condition.target:
            target = self.label(condition.target)
        elif condition.within:
            target = f"somewhere in {self.label(condition.within)}"
        else:
            target = "somewhere I can see it"
        return {
            Pred.IS_HELD: f"get {what} to {target}",
            Pred.IS_PLACED: f"put {what} on {target}",
            Pred.IN_ROOM: f"take {what} to {target}",
            Pred.IS_NEAR: f"get {what} next to {target}",
        }.get(condition.pred, f"reach {what}")
