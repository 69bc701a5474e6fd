"""What the executive says to a person: steps, goals, assumptions and failures in words.

"why?" and "what are you doing?" get the current step, the goal it serves and the
assumptions it rests on; a failure report names the premise that turned out false
("there was no coke in the kitchen: I searched the kitchen table and the cupboard").
Pure functions over a snapshot: nothing here touches the robot or the KB.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property

from asp.actions import ROBOT, Atom, fact_of
from asp.goals import Condition, Goal, Wanted
from asp.view import KnowledgeView
from kb.facts import Pred
from kb.snapshot import KnowledgeSnapshot

Label = Callable[[str], str]
_MINTED = re.compile(r"_?a?[0-9]+$")


@dataclass(frozen=True)
class Labels:
    """Names things for a person: "Jamie", "the kitchen table", "the coke"."""

    snapshot: KnowledgeSnapshot
    asked: Mapping[str, Mapping[Pred, str]] = field(default_factory=dict)
    """What the task asks of the things it may use (cup_1 -> colour red), to name one
    the KB has forgotten since by what was asked for."""

    def __call__(self, thing: str) -> str:
        if thing == ROBOT:
            return "me"
        entity = self.snapshot.entities.get(thing)
        if entity is None:
            # a thing forgotten since (cup_2, not where it was guessed): its kind, and
            # what the person asked of it ("the red cup"), are the best name left
            base = _MINTED.sub("", thing)
            return self._asked_words(thing, base if base in self.snapshot.types else thing)
        if self.snapshot.types.is_a(entity.type, "human"):
            return entity.name or _words(thing)
        if self.snapshot.types.is_a(entity.type, "object") and entity.assumed:
            # by what the person asked for ("the red cup"): a white cup may well be there
            return self._view.label(thing)
        if self.snapshot.types.is_a(entity.type, "object"):
            # what the person can tell it by ("Mary's book", "the red book" beside the
            # blue one), never its id ("marys_book", "book1"); the only coke is "the coke"
            words = self._view.label(thing)
            if not words.startswith("the "):
                return words  # someone's: "Mary's book"
            if self._known_of_kind.get(entity.type, 0) > 1:
                words = self._told_apart(thing, entity.type) or words
                kind = _words(entity.type)
                return words.replace(f"{kind} {kind}", kind)  # an orange orange is an orange
            return "the " + (entity.label if entity.name else _words(entity.type))
        if self.snapshot.types.is_a(entity.type, "door"):
            return self._view.label(thing)  # "the door between the bedroom and ...", no id
        return "the " + entity.label

    def _told_apart(self, thing: str, kind: str) -> str | None:
        """Return "the red cup", "the small apple" or "the small red apple": the fewest
        of its qualities no other known thing of its kind shares; None if none does
        (of two red cokes, each is still "the red coke")."""
        own = self._looks.get(thing, {})
        others = [
            self._looks.get(e.id, {})
            for e in self.snapshot.entities.values()
            if e.id != thing and e.type == kind and not e.assumed
        ]
        for preds in ((Pred.COLOUR,), (Pred.SIZE,), (Pred.SIZE, Pred.COLOUR)):
            if not all(p in own and own[p] != kind for p in preds):
                continue
            if not any(all(o.get(p) == own[p] for p in preds) for o in others):
                return "the " + " ".join([*(own[p] for p in preds), _words(kind)])
        return None

    @cached_property
    def _looks(self) -> dict[str, dict[Pred, str]]:
        """Thing -> its believed colour and size, read once."""
        looks: dict[str, dict[Pred, str]] = {}
        for fact in self.snapshot.believed_facts():
            if fact.pred in (Pred.SIZE, Pred.COLOUR):
                looks.setdefault(str(fact.args[0]), {})[fact.pred] = str(fact.args[1])
        return looks

    def _asked_words(self, thing: str, kind: str) -> str:
        asked = self.asked.get(thing, {})
        owner = asked.get(Pred.OWNER)
        if owner is not None:
            return f"{self(owner)}'s {_words(kind)}"
        looks = [asked[p] for p in (Pred.SIZE, Pred.COLOUR) if p in asked]
        return "the " + " ".join([*looks, _words(kind)])

    @cached_property
    def _view(self) -> KnowledgeView:
        return KnowledgeView(self.snapshot)

    @cached_property
    def _known_of_kind(self) -> dict[str, int]:
        """Type -> how many things of it the robot has seen (assumed ones are no others)."""
        counts: dict[str, int] = {}
        for entity in self.snapshot.entities.values():
            if not entity.assumed:
                counts[entity.type] = counts.get(entity.type, 0) + 1
        return counts

    def kind(self, thing: str) -> str:
        """Return "a coke" for an object id, else its label."""
        entity = self.snapshot.entities.get(thing)
        types = self.snapshot.types
        if entity is not None and types.is_a(entity.type, "object") and not entity.name:
            return _a(_words(entity.type))
        return self(thing)


def _words(name: str) -> str:
    return name.replace("_", " ")


def _a(words: str) -> str:
    return f"{indefinite_article(words)} {words}"


_MASS_NOUNS = frozenset({"food", "water", "milk", "juice", "tea", "coffee", "bread", "rice",
                         "soup", "cereal", "sugar", "salt", "ice", "toast", "soap", "paper",
                         "money", "fruit juice", "cheese", "butter", "pasta"})
"""Nouns said of stuff, not of one thing: "some water", never "a water"."""


def indefinite_article(words: str) -> str:
    """Return "a" or "an" for ``words`` by their first sound ("an apple", "a unicorn"),
    "some" for stuff ("some water", "some food")."""
    if words.split()[-1:] and words.split()[-1] in _MASS_NOUNS:
        return "some"
    sounds_like_you = words.startswith(("uni", "use", "usu", "eu", "one"))
    return "an" if words[:1] in "aeiou" and not sounds_like_you else "a"


def join(names: Sequence[str]) -> str:
    """Return "a, b and c" ("" for nothing)."""
    names = list(dict.fromkeys(names))
    if len(names) <= 1:
        return "".join(names)
    return ", ".join(names[:-1]) + " and " + names[-1]


def step_text(action: str, args: Sequence[str], label: Label) -> str:
    """Return a step as a person says it; unknown actions read as name(args)."""
    a = list(args)
    if action == "moveTo" and a:
        return f"go to {label(a[0])}"
    if action == "moveIn" and len(a) >= 1:
        return f"go into {label(a[0])}"
    if action == "pickup" and len(a) >= 2:
        return f"pick up {label(a[0])} from {label(a[1])}"
    if action == "putdown" and len(a) >= 2:
        return f"put {label(a[0])} on {label(a[1])}"
    if action == "findObj" and len(a) >= 2:
        return f"look for {label(a[0])} on {label(a[1])}"
    if action == "findPerson" and len(a) >= 2:
        return f"look for {label(a[0])} near {label(a[1])}"
    if action == "give" and len(a) >= 2:
        return f"give {label(a[0])} to {label(a[1])}"
    if action == "openDoor" and a:
        return f"open {label(a[0])}"
    return f"{action}({', '.join(a)})"


def condition_text(condition: Condition, goal: Goal, label: Label) -> str:
    """Return what one goal condition asks for ("bring a coke to Jamie")."""
    wanted = goal.wanted_by_key(condition.subject)
    thing = label(wanted.entity) if wanted.entity is not None else _wanted_words(wanted, label)
    target = condition.target
    if condition.subject == ROBOT or wanted.entity == ROBOT:
        if target is not None and target == goal.speaker:
            return "come to you"  # said to the speaker: not "go to Jamie"
        return f"go to {label(target)}" if target else "move"
    if condition.pred is Pred.IS_HELD:
        return f"get {thing}" if target == ROBOT else f"bring {thing} to {label(target or '')}"
    within = f" in {label(condition.within)}" if condition.within else ""
    if condition.pred is Pred.IS_PLACED:
        return f"put {thing} on {label(target)}" if target else f"find {thing}{within}"
    if condition.pred is Pred.IS_NEAR:
        return f"find {thing} near {label(target)}" if target else f"find {thing}{within}"
    if condition.pred is Pred.IN_ROOM:
        return f"take {thing} to {label(target or '')}"
    return f"{condition.pred.value} {thing}"


def _wanted_words(wanted: Wanted, label: Label) -> str:
    """Return what a want asks for as the person said it: "the red book", "Mary's cup",
    "two big boxes", "an apple"."""
    qualities = [v for p, v in wanted.constraints if p in (Pred.SIZE, Pred.COLOUR)]
    owner = next((v for p, v in wanted.constraints if p is Pred.OWNER), None)
    words = " ".join([*qualities, _words(wanted.type)])
    if wanted.count > 1:
        words = f"{wanted.count} {words}s"
    if owner is not None:
        return f"{label(owner)}'s {words}"
    if wanted.count > 1:
        return words
    return f"the {words}" if wanted.definite else _a(words)


def goal_text(goal: Goal, label: Label) -> str:
    """Return the whole goal in words ("bring a coke and a beer to Jamie"; "go to the
    kitchen, then come to you" with the places passed on the way first)."""
    stages = goal.stages or (0,) * (len(goal.conditions) + len(goal.waypoints))
    # in the order said: by stage, the places passed in a stage before its conditions
    said = sorted(
        [(stages[k], 1, k, c) for k, c in enumerate(goal.conditions)]
        + [(stages[len(goal.conditions) + k], 0, k, w) for k, w in enumerate(goal.waypoints)],
        key=lambda item: item[:3],
    )
    # (stage, the conditions said together); a place passed is a group of its own (-1)
    groups: list[tuple[int, list[str]]] = []
    for stage, is_condition, _, condition in said:
        text = condition_text(condition, goal, label)
        if is_condition and groups and groups[-1][0] == stage:
            groups[-1][1].append(text)
        else:
            groups.append((stage if is_condition else -1, [text]))
    return ", then ".join(join(texts) for _, texts in groups)


def met_text(
    condition: Condition, things: Sequence[str], label: Label, speaker: str | None = None
) -> str:
    """Return a condition that held before the task began, in words ("Mary already has
    the red book", "I'm already in the kitchen"); ``things`` are those it holds of."""
    target = condition.target
    if condition.subject == ROBOT:
        where = "near" if condition.pred is Pred.IS_NEAR else "in"
        return f"I'm already {where} {label(target or '')}"
    names = join([label(t) for t in things])
    several = len(things) > 1
    if condition.pred is Pred.IS_HELD:
        if target == ROBOT:
            return f"I already have {names}"
        if target == speaker:
            return f"you already have {names}"
        return f"{label(target or '')} already {'have' if several else 'has'} {names}"
    verb = "are" if several else "is"
    preposition = {Pred.IS_PLACED: "on", Pred.IS_NEAR: "near", Pred.IN_ROOM: "in"}.get(
        condition.pred, "at"
    )
    if target is None:
        known = f"I know where {names} {verb}"
        places = [w for w in (whereabouts(t, label) for t in things) if w]
        return f"{known} ({join(places)})" if places and len(things) == 1 else known
    return f"{names} {verb} already {preposition} {label(target)}"


def whereabouts(thing: str, label: Label) -> str:
    """Return where the KB believes a person or thing is ("near the counter in the
    kitchen", "on the desk"), or "" where the label knows no KB or it says nowhere."""
    if not isinstance(label, Labels):
        return ""
    believed = label.snapshot.believed_facts()

    def first(pred: Pred) -> str | None:
        return next((str(f.args[1]) for f in sorted(believed) if f.pred is pred
                     and f.args[0] == thing), None)

    near, on, room = first(Pred.IS_NEAR), first(Pred.IS_PLACED), first(Pred.IN_ROOM)
    spot = f"near {label(near)}" if near else f"on {label(on)}" if on else ""
    inside = f"in {label(room)}" if room else ""
    return " ".join(w for w in (spot, inside) if w)


def assumption_text(atom: Atom, label: Label) -> str:
    """Return an assumption in words ("the coke is on the kitchen table")."""
    fact = fact_of(atom)
    if len(fact.args) == 2:
        thing, place = (str(a) for a in fact.args)
        verb = {
            Pred.IS_PLACED: "is on",
            Pred.IS_NEAR: "is near",
            Pred.IN_ROOM: "is in",
            Pred.IS_HELD: "is held by",
        }.get(fact.pred)
        if verb is not None:
            name = label(thing)
            if plural(name):
                verb = verb.replace("is ", "are ", 1)  # "the chips are on the counter"
            return f"{name} {verb} {label(place)}"
    return str(fact)


def plural(words: str) -> bool:
    """Return True if ``words`` end in a plural noun: a kind named so ("chips"), never a
    name ("James")."""
    last = words.rsplit(" ", 1)[-1]
    return last[:1].islower() and last.endswith("s") and not last.endswith(("ss", "us", "is"))


def explain_step(
    step: str | None,
    position: tuple[int, int],
    goal: str,
    assumptions: Iterable[str],
) -> str:
    """Return the answer to "why?": the step, the goal it serves, what it rests on.

    ``position`` is (step number from 1, steps in the plan); no step and no goal means
    idle, a goal without a step that the plan for it is being made.
    """
    if step is None:
        if goal:
            return f"I am working out a plan to {goal}."
        return "I am not doing anything at the moment."
    number, total = position
    text = f"I am about to {step} (step {number} of {total}) to {goal}."
    premises = list(dict.fromkeys(assumptions))
    if premises:
        text += f" I am assuming that {join(premises)}."
    else:
        text += " I am not assuming anything I have not seen."
    return text


def nothing_found_text(
    thing: str,
    room: str | None,
    searched: Sequence[str],
    label: Label,
    room_of: Callable[[str], str | None] = lambda _place: None,
) -> str:
    """Return the failure report for a search: the premise and where the robot looked.

    With a ``room`` the premise is about it ("no coke in the kitchen"), and says so
    when the search went on outside it.
    """
    was = "were" if plural(_words(thing)) else "was"  # "there were no chips"
    if room is None:
        text = f"there {was} no {_words(thing)} where I looked"
    elif any(room_of(place) not in (room, None) for place in searched):
        text = f"there {was} no {_words(thing)} in {label(room)}, nor anywhere else I looked"
    else:
        text = f"there {was} no {_words(thing)} in {label(room)}"
    if searched:
        text += f": I searched {join([label(s) for s in searched])}"
    return text


def person_not_found_text(person: str, places: Sequence[str], label: Label) -> str:
    """Return the report of a search for a person that ran out of places to look."""
    text = f"I could not find {label(person)}"
    if places:
        text += f": I looked near {join([label(p) for p in places])}"
    return text


def ending_text(
    reason: str, looked: Sequence[str], held: Sequence[str], label: Label, back: str | None
) -> str:
    """Return a failure as the robot tells it: why, where it looked, what it holds.

    The reason comes first as it is, so it still reads as the step's own words.
    ``back`` says why it could not come back to the person (None: it did, or stands
    there). The places go in unless the reason already names them.
    """
    sentences = [reason if reason.endswith((".", "!", "?")) else reason + "."]
    if looked and "I searched" not in reason and "I looked" not in reason:
        sentences.append(f"I looked at {join([label(p) for p in looked])}.")
    if held:
        sentences.append(f"I still have {join([label(h) for h in held])}.")
    else:
        sentences.append("My hand is empty.")
    if back:
        sentences.append(_sentence(back))
    return " ".join(sentences)


def _sentence(text: str) -> str:
    text = text.strip()
    if not text:
        return text
    text = text[0].upper() + text[1:]
    return text if text.endswith((".", "!", "?")) else text + "."
