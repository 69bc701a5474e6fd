"""Things the KB knows are in someone's hands: said, not searched for (issue 14).

The robot cannot take a thing out of a person's hand, so when the only known things
a command asks for are held by someone (Mary got the only coke), searching the house
for them cannot succeed. Algorithm 1 assumes a new instance only when the KB knows too
few, and a thing in Mary's hand is known: asked for "the coke", "it", "a coke" or "coke"
the robot answers at once with who has it, searches nothing, and asks where to look if
there is another.

It looks for another (saying first that the one it knows of is with Mary, so the search
and its report are no surprise) when the person thinks there is one: the command says
where ("a coke from the kitchen", "look on the counter"), asks for a number of them
("two cokes": more than it knows of), or the robot was told of one it has not seen yet.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from asp.goals import Condition, Goal, Wanted
from asp.places import likely_places
from asp.run.report import Labels, join
from asp.view import KnowledgeView
from kb.facts import Pred
from kb.frames import ROBOT, Attr, Frame
from kb.snapshot import KnowledgeSnapshot


@dataclass(frozen=True)
class HeldElsewhere:
    """A wanted thing whose known instances are too few once those in others' hands
    are left out: ``holders`` (ids) have them."""

    key: str
    word: str
    """The thing's words ("coke", "blue cup")."""
    holders: tuple[str, ...]
    count: int
    definite: bool
    """The command referred to the thing itself ("the coke", "it")."""
    kind: str = "object"
    """The thing's type."""
    another_likely: bool = False
    """The person thinks there is another: the command says where to look or how many,
    or the robot was told of one it has not seen yet."""

    @property
    def searched_for(self) -> bool:
        """Return True if the robot looks for another instead of refusing."""
        return not self.definite and self.another_likely


@dataclass(frozen=True)
class HeldNotice:
    """What to say of the things in others' hands for one command."""

    items: tuple[HeldElsewhere, ...]
    snapshot: KnowledgeSnapshot
    answers_only: bool = False
    """Every condition of the goal only finds things ("where is the coke?")."""

    @property
    def refusal(self) -> str:
        """Return why the command is not run ("" when it may run)."""
        refused = [i for i in self.items if not i.searched_for]
        if not refused:
            return ""
        said = " ".join(self._has(i) for i in refused)
        if self.answers_only:
            return said
        more = "another" if all(i.count == 1 for i in refused) else "more"
        return (
            f"{said[:-1]}, and I can't take things out of people's hands. If there is"
            f" {more}, ask me again and say where to look{self._as_in(refused[0])}."
        )

    def covers(self, type_name: str) -> bool:
        """Return True if the looking words for ``type_name`` are this notice's."""
        return any(i.key == type_name or i.word == type_name for i in self.items)

    def looking(self, first_places: Mapping[str, str]) -> str:
        """Return "The coke I know of is with Mary; I'll look for another on the kitchen
        table first." for each thing searched for anew (wanted key -> first place)."""
        sentences = []
        for item in (i for i in self.items if i.searched_for):
            place = first_places.get(item.key) or first_places.get(item.word.replace(" ", "_"))
            known = self._known_of(item)
            if place is None:
                sentences.append(f"{known}.")
                continue
            more = "another" if item.count == 1 else "others"
            sentences.append(f"{known}; I'll look for {more} {self._on(place)} first.")
        return " ".join(sentences)

    def report(self) -> str:
        """Return "The coke I know of is with Mary." for a search that ran out."""
        return " ".join(f"{self._known_of(i)}." for i in self.items)

    def _known_of(self, item: HeldElsewhere) -> str:
        plural = len(item.holders) > 1
        things = f"{item.word}s" if plural else item.word
        verb = "are" if plural else "is"
        return f"The {things} I know of {verb} with {self._who(item.holders)}"

    def _has(self, item: HeldElsewhere) -> str:
        holders = self._who(item.holders)
        plural = len(item.holders) > 1
        speaker_only = item.holders == (self.snapshot.speaker,)
        verb = "have" if plural or speaker_only else "has"
        things = f"{item.word}s" if plural or item.count > 1 else item.word
        # "a coke" asked for: the one it knows of is only one of maybe many
        things = f"the {things}" if item.definite else f"the only {things} I know of"
        return f"{holders[:1].upper()}{holders[1:]} {verb} {things}."

    def _as_in(self, item: HeldElsewhere) -> str:
        """Return words the person could say back (', as in "a coke from the kitchen"',
        the room where such things are likeliest): a place said with the request makes
        the robot look (``another_likely``)."""
        view = KnowledgeView(self.snapshot)
        rooms = (view.room_of(p) for p in likely_places(view, item.kind))
        room = next((r for r in rooms if r is not None), None)
        if room is None:
            return ""
        article = "an" if item.word[:1] in "aeiou" else "a"
        return f', as in "{article} {item.word} from {Labels(self.snapshot)(room)}"'

    def _who(self, people: Iterable[str]) -> str:
        labels = Labels(self.snapshot)
        return join(["you" if p == self.snapshot.speaker else labels(p) for p in people])

    def _on(self, place: str) -> str:
        view = KnowledgeView(self.snapshot)
        preposition = "near" if view.is_a(place, "human") else "on"
        words = f"{preposition} {Labels(self.snapshot)(place)}"
        room = view.room_of(place)
        if room is None or Labels(self.snapshot)(room).removeprefix("the ") in words:
            return words
        return f"{words} in {Labels(self.snapshot)(room)}"


def held_by_others(
    goal: Goal, snapshot: KnowledgeSnapshot, frames: Iterable[Frame] = ()
) -> HeldNotice:
    """Return what of ``goal`` the KB knows to be in the hands of people it is not for."""
    view = KnowledgeView(snapshot)
    frames = tuple(frames)
    items = []
    for wanted in goal.wanted:
        if wanted.entity == ROBOT or (wanted.entity and view.is_a(wanted.entity, "human")):
            continue
        holders = _holders(wanted, goal, view)
        if holders:
            items.append(
                HeldElsewhere(
                    wanted.key,
                    _words(wanted),
                    holders,
                    wanted.count,
                    wanted.entity is not None or _definite(wanted, frames),
                    kind=wanted.type,
                    another_likely=_another_likely(wanted, goal, frames, view),
                )
            )
    return HeldNotice(tuple(items), snapshot, all(_finds(c) for c in goal.conditions))


def _holders(wanted: Wanted, goal: Goal, view: KnowledgeView) -> tuple[str, ...]:
    """Return who holds the known instances of ``wanted`` when too few are left free
    (none: enough are free, or nobody holds any)."""
    receivers = {c.target for c in goal.conditions if c.pred is Pred.IS_HELD}
    if wanted.entity is not None:
        known: list[str] = [wanted.entity]
    else:
        known = [
            e.id
            for e in view.of_type(wanted.type)
            if not e.assumed and wanted.fits(e.id, view)
        ]
    held: dict[str, str] = {}
    for thing in known:
        holder = next((str(f.args[1]) for f in view.believed(Pred.IS_HELD, thing)), None)
        if holder is not None and holder != ROBOT and holder not in receivers:
            held[thing] = holder
    if not held or len(known) - len(held) >= wanted.count:
        return ()
    return tuple(dict.fromkeys(held.values()))


def _definite(wanted: Wanted, frames: tuple[Frame, ...]) -> bool:
    """Return True unless a frame about the thing says "a", "some", "another" (or is a
    bare "coke", which the parser calls indefinite) or a number: "it" says none."""
    for frame in frames:
        if frame.object not in (wanted.key, wanted.type):
            continue
        for modifier in frame.modifiers_of(frame.object):
            if modifier.attr is Attr.NUMBER:
                return False
            if modifier.attr is Attr.DETERMINER and modifier.value != "definite":
                return False
    return True


def _another_likely(
    wanted: Wanted, goal: Goal, frames: tuple[Frame, ...], view: KnowledgeView
) -> bool:
    """Return True if the person thinks there is another of the thing: the command says
    where to look ("a coke from the kitchen") or how many ("two cokes"), or the KB has an
    instance it was told of and has not seen yet."""
    if any(hint.subject == wanted.key for hint in goal.assumptions):
        return True
    counted = any(
        m.attr is Attr.NUMBER
        for f in frames
        if f.object in (wanted.key, wanted.type)
        for m in f.modifiers_of(f.object)
    )
    return counted or any(e.assumed and wanted.fits(e.id, view) for e in view.of_type(wanted.type))


def _finds(condition: Condition) -> bool:
    return condition.target is None and condition.pred in (Pred.IS_PLACED, Pred.IS_NEAR)


def _words(wanted: Wanted) -> str:
    colours = [v for p, v in wanted.constraints if p in (Pred.COLOUR, Pred.SIZE)]
    return " ".join([*colours, wanted.type]).replace("_", " ")
