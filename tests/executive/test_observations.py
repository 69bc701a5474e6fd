"""Folding observations into the KB: matching, minting, absence, one transaction."""

from __future__ import annotations

import pytest
from exec_worlds import kb_of, world

from kb.facts import Fact
from kb.observations import fold, perception_label, reconcile_holding
from kb.robot import Detection, Observation
from kb.snapshot import Source
from kb.store import KnowledgeBase, KnowledgeBaseError

KNOWN_COKE = "    - {id: coke1, type: coke, on: cupboard, size: small}"


def f(pred: str, *args: str) -> Fact:
    return Fact.of(pred, *args)


def look(*detections: Detection, searched: tuple[str, ...] = ("cupboard",)) -> Observation:
    return Observation(5.0, "kitchen", "cupboard", (), detections, searched)


def coke(size: str = "small", on: str = "cupboard") -> Detection:
    return Detection("coke", "coke", "kitchen", on=on, size=size)


def test_a_similar_object_seen_where_it_was_believed_is_the_same_entity() -> None:
    kb = kb_of(world(known=KNOWN_COKE))
    folded = fold(kb, [look(coke())])
    assert folded.seen == ("coke1",) and folded.new == ()


def test_a_similar_object_of_another_size_is_a_new_entity() -> None:
    kb = kb_of(world(known=KNOWN_COKE))
    folded = fold(kb, [look(coke(size="big"))])
    assert len(folded.new) == 1 and kb.holds(f("isPlaced", folded.new[0], "cupboard"))


def test_a_look_alike_of_another_colour_is_a_new_entity_not_the_known_one() -> None:
    kb = kb_of(world(known="    - {id: cup1, type: cup, on: cupboard, colour: red}"))
    blue = Detection("cup", "cup", "kitchen", on="cupboard", colour="blue")
    (thing,) = fold(kb, [look(blue)]).new
    assert thing != "cup1" and not kb.holds(f("colour", "cup1", "blue"))
    assert kb.holds(f("colour", thing, "blue"))


def test_a_detection_at_an_assumed_place_confirms_the_assumed_instance() -> None:
    kb = kb_of(world())
    thing = kb.add_entity("coke", id_hint="coke", assumed=True).id
    kb.assume(f("isPlaced", thing, "cupboard"), Source.GUESSED)
    fold(kb, [look(coke())], focus=(thing,))
    entity = kb.entity(thing)
    assert entity is not None and not entity.assumed
    assert kb.holds(f("isPlaced", thing, "cupboard")) and not kb.is_assumed(
        f("isPlaced", thing, "cupboard")
    )


def test_a_new_object_is_believed_graspable_like_its_kind() -> None:
    kb = kb_of(world())
    (thing,) = fold(kb, [look(coke())]).new
    assert kb.holds(f("graspable", thing))


def test_a_specific_object_keeps_its_label() -> None:
    kb = kb_of(world())
    (thing,) = fold(kb, [look(Detection("marys_book", "book", "kitchen", on="cupboard"))]).new
    entity = kb.entity(thing)
    assert entity is not None and perception_label(entity) == "marys_book"


def test_an_object_missing_from_a_searched_place_loses_its_place_and_is_forgotten() -> None:
    kb = kb_of(world(known=KNOWN_COKE))
    folded = fold(kb, [look()])
    assert folded.gone == (f("isPlaced", "coke1", "cupboard"),)
    assert folded.removed == ("coke1",) and kb.entity("coke1") is None


def test_a_searched_place_is_marked_searched() -> None:
    kb = kb_of(world())
    fold(kb, [look()])
    assert kb.searched() == frozenset({"cupboard"})


def test_a_thing_seen_earlier_in_the_step_is_not_missing_when_a_later_look_misses_it() -> None:
    kb = kb_of(world(known=KNOWN_COKE))
    glance = Observation(4.0, "kitchen", None, (), (coke(),), ())
    fold(kb, [glance, look()])
    assert kb.holds(f("isPlaced", "coke1", "cupboard"))


def test_a_thing_hidden_in_one_look_and_seen_in_the_next_is_the_same_thing() -> None:
    kb = kb_of(world(known=KNOWN_COKE))
    later = Observation(6.0, "kitchen", "cupboard", (), (coke(),), ())
    folded = fold(kb, [look(), later])
    assert folded.new == () and folded.removed == ()
    assert kb.holds(f("isPlaced", "coke1", "cupboard"))


def test_the_object_a_step_is_about_is_not_forgotten_when_missing() -> None:
    kb = kb_of(world(known=KNOWN_COKE))
    fold(kb, [look()], focus=("coke1",))
    assert kb.entity("coke1") is not None


def test_a_place_seen_only_in_part_keeps_what_the_kb_puts_there() -> None:
    kb = kb_of(world(known=KNOWN_COKE))
    fold(kb, [look(searched=())])
    assert kb.holds(f("isPlaced", "coke1", "cupboard"))


def test_the_robot_is_believed_where_it_observed_itself() -> None:
    kb = kb_of(world())
    fold(kb, [look()])
    assert kb.holds(f("inRoom", "robot", "kitchen")) and kb.holds(f("isNear", "robot", "cupboard"))


def test_a_grasp_the_gripper_does_not_report_is_forgotten() -> None:
    kb = kb_of(world(known=KNOWN_COKE))
    kb.believe(f("inHand", "coke1", "hand"), 1.0)
    assert reconcile_holding(kb, look(searched=())) == (f("inHand", "coke1", "hand"),)
    assert kb.holds(f("empty", "hand")) and not kb.holds(f("inHand", "coke1", "hand"))


def test_a_fault_during_a_fold_leaves_the_kb_as_it_was(monkeypatch: pytest.MonkeyPatch) -> None:
    kb = kb_of(world(known=KNOWN_COKE))
    before = (kb.beliefs(), kb.assumptions(), dict(kb.entities()))

    def broken(place: str) -> None:
        raise KnowledgeBaseError("the disk is full")

    monkeypatch.setattr(KnowledgeBase, "mark_searched", lambda self, place: broken(place))
    with pytest.raises(KnowledgeBaseError):
        fold(kb, [look(coke(size="big"))])
    assert (kb.beliefs(), kb.assumptions(), dict(kb.entities())) == before


def test_a_similar_object_held_by_a_person_is_believed_held() -> None:
    kb = kb_of(world())
    (thing,) = fold(kb, [look(Detection("cup", "cup", "study", held_by="jamie"), searched=())]).new
    assert kb.holds(f("isHeld", thing, "jamie"))


def assumed_cup_of_jamie(kb: KnowledgeBase) -> str:
    thing = kb.add_entity("cup", id_hint="cup", assumed=True).id
    kb.assume(f("isPlaced", thing, "cupboard"), Source.GUESSED)
    kb.assume(f("owner", thing, "jamie"), Source.TOLD)
    return thing


def test_any_cup_is_not_someones_cup() -> None:
    kb = kb_of(world())
    thing = assumed_cup_of_jamie(kb)
    folded = fold(kb, [look(Detection("cup", "cup", "kitchen", on="cupboard"))])
    # a cup of no one's in particular, and Jamie's is not on the searched cupboard
    assert thing not in folded.seen and len(folded.new) == 1
    assert thing in folded.removed


def test_a_personal_thing_seen_is_the_owners_thing_assumed_and_called_by_its_label() -> None:
    kb = kb_of(world())
    thing = assumed_cup_of_jamie(kb)
    seen = Detection("jamies_cup", "cup", "kitchen", on="cupboard", owner="jamie")
    folded = fold(kb, [look(seen)])
    entity = kb.entity(thing)
    assert folded.seen == (thing,)
    assert entity is not None and not entity.assumed
    assert perception_label(entity) == "jamies_cup"  # what the gripper will report
    assert kb.holds(f("owner", thing, "jamie")) and not kb.is_assumed(f("owner", thing, "jamie"))


def test_a_thing_lost_from_its_place_and_seen_elsewhere_is_that_thing() -> None:
    kb = kb_of(world(known=KNOWN_COKE))
    kb.retract(f("isPlaced", "coke1", "cupboard"), 4.0)
    folded = fold(kb, [look(coke(on="kitchen_table"), searched=())])
    assert folded.new == () and kb.holds(f("isPlaced", "coke1", "kitchen_table"))


def test_of_two_lost_look_alikes_a_sighting_is_neither() -> None:
    two = KNOWN_COKE + "\n    - {id: coke2, type: coke, on: cupboard, size: small}"
    kb = kb_of(world(known=two))
    for thing in ("coke1", "coke2"):
        kb.retract(f("isPlaced", thing, "cupboard"), 4.0)
    assert len(fold(kb, [look(coke(on="kitchen_table"), searched=())]).new) == 1


def test_a_thing_seen_elsewhere_in_the_look_that_finds_its_place_empty_moved() -> None:
    kb = kb_of(world(known=KNOWN_COKE))
    folded = fold(kb, [look(coke(on="kitchen_table"))])
    assert folded.new == () and folded.removed == ()
    assert kb.holds(f("isPlaced", "coke1", "kitchen_table"))


def test_a_thing_seen_then_lost_and_guessed_elsewhere_is_the_one_seen_again() -> None:
    kb = kb_of(world(known=KNOWN_COKE))
    kb.retract(f("isPlaced", "coke1", "cupboard"), 4.0)
    kb.assume(f("isPlaced", "coke1", "dining_table"), Source.GUESSED)
    folded = fold(kb, [look(coke(on="kitchen_table"), searched=())])
    assert folded.new == () and kb.holds(f("isPlaced", "coke1", "kitchen_table"))
