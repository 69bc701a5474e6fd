"""Beliefs and assumptions drawn in the house: green and orange points at their places."""

from __future__ import annotations

from pathlib import Path

import pytest
from telemetry_rrd import Chunks, column, read_rrd

from chatbot.telemetry import KnowledgeRecorder, open_recorder, paths
from chatbot.telemetry.knowledge import ASSUMED_RGBA, BELIEVED_RGBA, knowledge_marks
from kb.facts import Fact, Pred
from kb.snapshot import Assumption, Belief, Entity, KnowledgeSnapshot, Source
from sim.scene import BoxGeom, HouseScene

GREY = (0.5, 0.5, 0.5, 1.0)
SCENE = HouseScene(
    "tiny",
    (
        BoxGeom("kitchen", "floor", (2.0, 2.0, 0.0), (2.0, 2.0, 0.01), GREY, "kitchen"),
        BoxGeom("cupboard", "furniture", (1.0, 0.5, 0.5), (0.4, 0.3, 0.5), GREY, "cupboard"),
        BoxGeom("fridge", "furniture", (3.0, 0.5, 0.9), (0.4, 0.4, 0.9), GREY, "fridge"),
        BoxGeom("wall0", "wall", (0.0, 2.0, 1.0), (0.05, 2.0, 1.0), GREY),
    ),
)
PLACES = frozenset({"kitchen", "cupboard", "fridge"})
ENTITIES = {
    e.id: e
    for e in (
        Entity("kitchen", "room"),
        Entity("cupboard", "cupboard"),
        Entity("fridge", "fridge"),
        Entity("coke1", "coke"),
        Entity("coke_a1", "coke", assumed=True),
        Entity("jamie", "human", "Jamie"),
    )
}


def fact(pred: Pred, *args: str) -> Fact:
    return Fact(pred, args)


def snapshot(beliefs: list[Fact], assumptions: list[Fact]) -> KnowledgeSnapshot:
    return KnowledgeSnapshot(
        entities=ENTITIES,
        beliefs=frozenset(Belief(f, 1.0) for f in beliefs),
        assumptions=frozenset(Assumption(f, Source.GUESSED) for f in assumptions),
    )


KNOWN = snapshot(
    [
        fact(Pred.IS_PLACED, "coke1", "cupboard"),
        fact(Pred.IN_ROOM, "coke1", "kitchen"),
        fact(Pred.IN_ROOM, "jamie", "kitchen"),
        fact(Pred.IS_NEAR, "robot", "cupboard"),
    ],
    [fact(Pred.IS_PLACED, "coke_a1", "fridge")],
)


def record(path: Path, *snapshots: KnowledgeSnapshot) -> Chunks:
    recorder = open_recorder(f"save:{path}")
    assert recorder is not None
    recorder.log_house(SCENE)
    listener = KnowledgeRecorder(recorder)
    for known in snapshots:
        listener(known)
    recorder.close()
    return read_rrd(path)


@pytest.fixture
def known(tmp_path: Path) -> Chunks:
    return record(tmp_path / "known.rrd", KNOWN)


def packed(rgba: tuple[int, ...]) -> int:
    red, green, blue, alpha = rgba
    return (red << 24) | (green << 16) | (blue << 8) | alpha


def test_beliefs_are_labelled_green_points(known: Chunks) -> None:
    batches = known["/" + paths.BELIEFS]
    assert column(batches, "Points3D:labels") == [["coke1 on cupboard", "Jamie in kitchen"]]
    assert column(batches, "Points3D:colors") == [[packed(BELIEVED_RGBA)] * 2]


def test_assumptions_are_labelled_orange_points(known: Chunks) -> None:
    batches = known["/" + paths.ASSUMPTIONS]
    assert column(batches, "Points3D:labels") == [["coke a1 on fridge?"]]
    assert column(batches, "Points3D:colors") == [[packed(ASSUMED_RGBA)]]


def test_an_assumed_thing_is_drawn_above_its_place(known: Chunks) -> None:
    [[(x, y, z)]] = column(known["/" + paths.ASSUMPTIONS], "Points3D:positions")
    assert 2.6 < x < 3.4 and y == pytest.approx(0.5) and z > 1.8


def test_the_knowledge_document_says_what_is_seen_and_assumed_in_words(known: Chunks) -> None:
    [[text]] = column(known["/" + paths.KNOWLEDGE_TEXT], "TextDocument:text")
    seen, assumed = text.split("## What I assume")
    # the two cokes, one seen and one assumed, are told apart by number, not by id
    assert "- the coke (1 of 2) is on the cupboard" in seen and "- Jamie is in the kitchen" in seen
    assert "- the coke (2 of 2) is on the fridge (guessed)" in assumed
    assert "isPlaced" not in text


def test_the_knowledge_as_facts_lists_beliefs_and_assumptions_apart(known: Chunks) -> None:
    [[text]] = column(known["/" + paths.KNOWLEDGE_ATOMS], "TextDocument:text")
    believed, assumed = text.split("## Assumed")
    assert "- isPlaced(coke1,cupboard)" in believed
    assert "- isPlaced(coke_a1,fridge) (guessed)" in assumed


def test_the_same_knowledge_twice_is_logged_once(tmp_path: Path) -> None:
    chunks = record(tmp_path / "twice.rrd", KNOWN, KNOWN)
    assert len(column(chunks["/" + paths.BELIEFS], "Points3D:labels")) == 1


def test_an_assumption_given_up_is_cleared_from_the_view(tmp_path: Path) -> None:
    chunks = record(tmp_path / "gone.rrd", KNOWN, snapshot([], []))
    assert column(chunks["/" + paths.ASSUMPTIONS], "Clear:is_recursive") == [[False]]


def test_a_thing_on_furniture_is_not_drawn_again_in_its_room() -> None:
    things = [(m.thing, m.place) for m in knowledge_marks(KNOWN, PLACES)]
    assert ("coke1", "cupboard") in things and ("coke1", "kitchen") not in things


def test_furniture_in_its_room_is_left_to_the_house() -> None:
    known = snapshot([fact(Pred.IN_ROOM, "cupboard", "kitchen")], [])
    assert knowledge_marks(known, PLACES) == ()


def test_the_robot_is_left_to_the_sim() -> None:
    assert all(m.thing != "robot" for m in knowledge_marks(KNOWN, PLACES))


def test_a_place_the_house_does_not_have_is_skipped() -> None:
    known = snapshot([fact(Pred.IS_PLACED, "coke1", "cupboard")], [])
    assert knowledge_marks(known, frozenset({"fridge"})) == ()


def test_a_belief_wins_over_the_same_assumption() -> None:
    on_cupboard = fact(Pred.IS_PLACED, "coke1", "cupboard")
    [mark] = knowledge_marks(snapshot([on_cupboard], [on_cupboard]), PLACES)
    assert not mark.assumed
