"""What the robot knows, drawn in the house: beliefs in green, assumptions in orange.

Each fact that puts a thing or a person at a place (isPlaced, isNear, inRoom) becomes
a labelled point above that place's box, the places being the floors and furniture the
Recorder logged with the house. Things at one place stand in a row so that none hides
another. A thing placed on furniture is not drawn again in its room. The facts
themselves also go to two TextDocuments: in words for the viewer's knowledge panel,
and as the planner's atoms at ``knowledge/atoms``.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import rerun as rr

from chatbot.knowledge_words import STATIC, known_in_words
from chatbot.telemetry.paths import ASSUMPTIONS, BELIEFS, KNOWLEDGE_ATOMS, KNOWLEDGE_TEXT
from chatbot.telemetry.recorder import Recorder
from kb.facts import Fact, Pred
from kb.snapshot import KnowledgeSnapshot
from sim.scene import BoxGeom

BELIEVED_RGBA = (40, 180, 70, 255)
ASSUMED_RGBA = (255, 140, 0, 255)
ROW_SPACING_M = 0.15
"""Distance between two things drawn at one place."""
LIFT_M = 0.12
"""How far above its place's top a thing is drawn."""
RADIUS_M = 0.05
PLACING = (Pred.IS_PLACED, Pred.IS_NEAR, Pred.IN_ROOM)
"""The facts that say where something is, most specific first."""


@dataclass(frozen=True)
class Mark:
    """One thing drawn at one place: believed or assumed."""

    thing: str
    place: str
    label: str
    assumed: bool


class KnowledgeRecorder:
    """A knowledge listener: logs each KnowledgeSnapshot it is given, if it changed."""

    def __init__(self, recorder: Recorder) -> None:
        self.recorder = recorder
        self._last: tuple[tuple[Mark, ...], str, str] | None = None

    def __call__(self, snapshot: KnowledgeSnapshot) -> None:
        marks = knowledge_marks(snapshot, frozenset(self.recorder.places))
        text, atoms = knowledge_words(snapshot), knowledge_text(snapshot)
        if (marks, text, atoms) == self._last:
            return  # the same picture: a replan or a step that taught nothing
        self._last = (marks, text, atoms)
        with self.recorder.lock:
            self.recorder.clock.stamp(self.recorder.stream)
            self._log_marks(BELIEFS, [m for m in marks if not m.assumed], BELIEVED_RGBA)
            self._log_marks(ASSUMPTIONS, [m for m in marks if m.assumed], ASSUMED_RGBA)
            for path, document in ((KNOWLEDGE_TEXT, text), (KNOWLEDGE_ATOMS, atoms)):
                markdown = rr.TextDocument(document, media_type=rr.MediaType.MARKDOWN)
                self.recorder.stream.log(path, markdown)

    def _log_marks(self, path: str, marks: list[Mark], rgba: tuple[int, ...]) -> None:
        if not marks:
            self.recorder.stream.log(path, rr.Clear(recursive=False))
            return
        self.recorder.stream.log(
            path,
            rr.Points3D(
                positions(marks, self.recorder.places),
                labels=[m.label for m in marks],
                colors=[list(rgba)] * len(marks),
                radii=[RADIUS_M] * len(marks),
            ),
        )


def knowledge_marks(snapshot: KnowledgeSnapshot, places: frozenset[str]) -> tuple[Mark, ...]:
    """Return one mark per thing and place, beliefs first; only at ``places``.

    A thing that has a mark on furniture gets none in its room; a belief wins over an
    assumption of the same fact. The robot and the places themselves are left out: the
    house and the sim draw them.
    """
    facts = [(b.fact, False) for b in snapshot.beliefs]
    facts += [(a.fact, True) for a in snapshot.assumptions]
    candidates = sorted(
        ((f, a) for f, a in facts if f.pred in PLACING and f.args[0] != "robot"), key=_order
    )
    placed = {(str(f.args[0]), a) for f, a in candidates if f.pred is not Pred.IN_ROOM}
    marks: dict[tuple[str, str], Mark] = {}
    for fact, assumed in candidates:
        thing, place = str(fact.args[0]), str(fact.args[1])
        if place not in places or thing in places or (thing, place) in marks:
            continue  # furniture in its room is drawn by the house already
        if fact.pred is Pred.IN_ROOM and (thing, assumed) in placed:
            continue
        entity = snapshot.entities.get(thing)
        name = entity.label if entity is not None else thing.replace("_", " ")
        marks[(thing, place)] = Mark(thing, place, _label(name, fact, assumed), assumed)
    return tuple(sorted(marks.values(), key=lambda m: (m.assumed, m.place, m.thing)))


def _order(item: tuple[Fact, bool]) -> tuple[bool, int, Fact]:
    """Beliefs before assumptions, then the most specific placing first."""
    fact, assumed = item
    return assumed, PLACING.index(fact.pred), fact


def _label(name: str, fact: Fact, assumed: bool) -> str:
    relation = {Pred.IS_PLACED: "on", Pred.IS_NEAR: "near", Pred.IN_ROOM: "in"}[fact.pred]
    return f"{name} {relation} {fact.args[1]}" + ("?" if assumed else "")


def positions(marks: Iterable[Mark], places: dict[str, BoxGeom]) -> list[list[float]]:
    """Return a point per mark: above its place's box, in a row per place."""
    seen: dict[str, int] = {}
    points = []
    for mark in marks:
        box = places[mark.place]
        slot = seen.get(mark.place, 0)
        seen[mark.place] = slot + 1
        x, y, z = box.centre
        left = x - box.half_size[0]
        points.append([left + ROW_SPACING_M * (slot + 0.5), y, z + box.half_size[2] + LIFT_M])
    return points


def knowledge_words(snapshot: KnowledgeSnapshot) -> str:
    """Return what the robot knows and assumes in words, as markdown, sorted."""
    believed, assumed = known_in_words(snapshot)
    lines = ["## What I have seen", *_items(believed), "", "## What I assume (not seen yet)"]
    return "\n".join([*lines, *_items(assumed)])


def knowledge_text(snapshot: KnowledgeSnapshot) -> str:
    """Return the beliefs and assumptions as the planner's facts, markdown, sorted."""
    believed = sorted(str(b.fact) for b in snapshot.beliefs if b.fact.pred not in STATIC)
    assumed = sorted(f"{a.fact} ({a.source.value})" for a in snapshot.assumptions)
    lines = ["## Believed (seen)", *_items(believed), "", "## Assumed (not seen yet)"]
    return "\n".join([*lines, *_items(assumed)])


def _items(facts: list[str]) -> list[str]:
    return [f"- {f}" for f in facts] or ["- nothing"]


"""Facts about the house that never change: left out of the document."""
