"""The SQLite knowledge base: seeding, minting, consistent beliefs, transactions, persistence."""

from __future__ import annotations

import threading
from collections.abc import Iterator
from pathlib import Path

import pytest
from kb_worlds import TINY

from kb.facts import Fact, Pred
from kb.history import Event
from kb.snapshot import Source
from kb.store import KnowledgeBase, KnowledgeBaseError, default_kb_path
from kb.world import load_world, parse_world


def f(pred: str, *args: str) -> Fact:
    return Fact.of(pred, *args)


@pytest.fixture
def kb() -> Iterator[KnowledgeBase]:
    with KnowledgeBase.from_world(parse_world(TINY)) as store:
        yield store


def believed(kb: KnowledgeBase) -> set[str]:
    return {str(b.fact) for b in kb.beliefs()}


# -- seeding -------------------------------------------------------------------------


def test_seeding_believes_each_door_once_with_its_rooms(kb: KnowledgeBase) -> None:
    doors = [b.fact for b in kb.beliefs() if b.fact.pred is Pred.DOOR]
    assert doors == [f("door", "hall_den", "hall", "den")]


def test_seeding_believes_the_house_the_robot_and_known_objects(kb: KnowledgeBase) -> None:
    expected = {
        "open(hall_den)",
        "inRoom(table,hall)",
        "placement(shelf)",
        "inRoom(robot,hall)",
        "isNear(robot,table)",
        "empty(hand)",
        "isPlaced(cup1,table)",
        "inRoom(cup1,hall)",
        "graspable(cup1)",
        "colour(cup1,red)",
        "gender(ann,female)",
        "inRoom(ann,hall)",
    }
    assert expected <= believed(kb)


def test_seeding_takes_nothing_from_the_truth_part(kb: KnowledgeBase) -> None:
    assert not kb.holds(f("isPlaced", "coke1", "shelf"))
    assert not kb.holds(f("isNear", "ann", "table"))


def test_seeding_keeps_the_worlds_assumptions_apart(kb: KnowledgeBase) -> None:
    (assumption,) = kb.assumptions()
    assert assumption.fact == f("isPlaced", "coke1", "shelf")
    assert assumption.source is Source.TOLD
    assert not kb.holds(assumption.fact)


def test_seeding_sets_the_speaker_and_the_grippers(kb: KnowledgeBase) -> None:
    assert kb.speaker == "ann" and kb.grippers == ("hand",)


def test_a_person_entity_has_their_gender_as_type(kb: KnowledgeBase) -> None:
    ann = kb.entity("ann")
    assert ann is not None and ann.type == "female" and ann.name == "Ann"


def test_the_default_house_starts_with_what_jamie_told_and_no_coke() -> None:
    with KnowledgeBase.from_world(load_world()) as kb:
        snapshot = kb.snapshot()
    assert Fact.of("isNear", "mary", "sofa") in snapshot.assumed_facts()
    assert snapshot.speaker == "jamie" and snapshot.of_type("coke") == ()


def test_reset_forgets_what_was_learnt(kb: KnowledgeBase) -> None:
    kb.add_entity("coke")
    kb.believe(f("isPlaced", "coke1", "shelf"), 3.0)
    kb.reset(parse_world(TINY))
    assert "coke_1" not in kb.entities() and not kb.holds(f("isPlaced", "coke1", "shelf"))


# -- entities ------------------------------------------------------------------------


def test_minting_names_an_entity_after_its_type(kb: KnowledgeBase) -> None:
    assert kb.add_entity("coke").id == "coke_1"
    assert kb.add_entity("coke").id == "coke_2"


def test_minting_never_reuses_the_id_of_a_removed_entity(kb: KnowledgeBase) -> None:
    kb.add_entity("coke")
    second = kb.add_entity("coke")
    kb.remove_entity(second.id)
    assert kb.add_entity("coke").id == "coke_3"


def test_minting_sanitises_the_hint(kb: KnowledgeBase) -> None:
    assert kb.add_entity("cup", id_hint="Mary's Cup!").id == "mary_s_cup_1"


def test_minting_turns_a_hostile_hint_into_a_plain_id(kb: KnowledgeBase) -> None:
    entity = kb.add_entity("coke", id_hint="coke). #program base. :- .")
    assert entity.id == "coke_program_base_1"


def test_minting_falls_back_to_the_type_when_the_hint_has_no_letters(kb: KnowledgeBase) -> None:
    assert kb.add_entity("apple", id_hint="42 :- .").id == "apple_1"


def test_minting_skips_ids_the_world_already_uses(kb: KnowledgeBase) -> None:
    kb.add_entity("cup", id_hint="cup1")  # cup1_1
    assert kb.add_entity("table", id_hint="hall").id == "hall_1"


def test_an_unknown_type_is_refused(kb: KnowledgeBase) -> None:
    with pytest.raises(KnowledgeBaseError, match="unknown type"):
        kb.add_entity("teapot")


def test_an_assumed_entity_becomes_seen_when_confirmed(kb: KnowledgeBase) -> None:
    coke = kb.add_entity("coke", assumed=True)
    kb.confirm_entity(coke.id)
    assert kb.entity(coke.id) is not None and not kb.entity(coke.id).assumed  # type: ignore[union-attr]


def test_removing_an_entity_forgets_its_facts(kb: KnowledgeBase) -> None:
    kb.remove_entity("cup1")
    assert not any("cup1" in fact for fact in believed(kb))


# -- beliefs -------------------------------------------------------------------------


def test_a_belief_replaces_a_conflicting_older_one(kb: KnowledgeBase) -> None:
    kb.believe(f("isPlaced", "cup1", "shelf"), 5.0)
    assert kb.holds(f("isPlaced", "cup1", "shelf"))
    assert not kb.holds(f("isPlaced", "cup1", "table"))


def test_an_object_moved_to_a_place_is_in_that_places_room(kb: KnowledgeBase) -> None:
    kb.believe(f("isPlaced", "cup1", "shelf"), 5.0)
    assert kb.holds(f("inRoom", "cup1", "den")) and not kb.holds(f("inRoom", "cup1", "hall"))


def test_the_robot_is_near_one_place_at_a_time(kb: KnowledgeBase) -> None:
    kb.believe(f("isNear", "robot", "ann"), 1.0)
    assert not kb.holds(f("isNear", "robot", "table"))


def test_the_robot_entering_a_room_is_no_longer_near_a_place_it_left(kb: KnowledgeBase) -> None:
    kb.believe(f("inRoom", "robot", "den"), 2.0)
    assert not kb.holds(f("isNear", "robot", "table"))


def test_picking_up_puts_the_object_in_the_hand_and_out_of_the_room(kb: KnowledgeBase) -> None:
    kb.believe(f("isHeld", "cup1", "robot"), 1.0)
    kb.believe(f("inHand", "cup1", "hand"), 1.0)
    assert kb.holds(f("isHeld", "cup1", "robot")) and kb.holds(f("inHand", "cup1", "hand"))
    assert not kb.holds(f("empty", "hand")) and not kb.holds(f("inRoom", "cup1", "hall"))
    assert not kb.holds(f("isPlaced", "cup1", "table"))


def test_putting_an_object_down_empties_the_gripper(kb: KnowledgeBase) -> None:
    kb.believe(f("inHand", "cup1", "hand"), 1.0)
    kb.believe(f("isPlaced", "cup1", "shelf"), 2.0)
    assert kb.holds(f("empty", "hand")) and not kb.holds(f("inHand", "cup1", "hand"))


def test_an_emptied_gripper_no_longer_holds_its_object(kb: KnowledgeBase) -> None:
    kb.believe(f("isHeld", "cup1", "robot"), 1.0)
    kb.believe(f("inHand", "cup1", "hand"), 1.0)
    kb.believe(f("empty", "hand"), 2.0)
    assert not kb.holds(f("inHand", "cup1", "hand")) and not kb.holds(f("isHeld", "cup1", "robot"))


def test_a_belief_seen_again_keeps_the_latest_time(kb: KnowledgeBase) -> None:
    kb.believe(f("isPlaced", "cup1", "table"), 7.0)
    (belief,) = [b for b in kb.beliefs() if b.fact == f("isPlaced", "cup1", "table")]
    assert belief.time == 7.0


def test_a_retracted_belief_is_gone(kb: KnowledgeBase) -> None:
    assert kb.retract(f("isPlaced", "cup1", "table"), 4.0)
    assert not kb.holds(f("isPlaced", "cup1", "table"))


def test_a_fact_about_an_unknown_entity_is_refused(kb: KnowledgeBase) -> None:
    with pytest.raises(KnowledgeBaseError, match="does not know"):
        kb.believe(f("isPlaced", "cup1", "sideboard"), 1.0)


def test_a_fact_about_an_unknown_gripper_is_refused(kb: KnowledgeBase) -> None:
    with pytest.raises(KnowledgeBaseError, match="not a gripper"):
        kb.believe(f("inHand", "cup1", "left_hand"), 1.0)


# -- assumptions ---------------------------------------------------------------------


def test_an_assumption_a_belief_confirms_is_dropped(kb: KnowledgeBase) -> None:
    kb.believe(f("isPlaced", "coke1", "shelf"), 3.0)
    assert kb.assumptions() == () and kb.holds(f("isPlaced", "coke1", "shelf"))
    assert any(h.event is Event.CONFIRMED for h in kb.history())


def test_an_assumption_a_belief_contradicts_is_dropped(kb: KnowledgeBase) -> None:
    kb.believe(f("isPlaced", "coke1", "table"), 3.0)
    assert not kb.is_assumed(f("isPlaced", "coke1", "shelf"))


def test_an_assumption_about_a_place_in_another_room_is_dropped(kb: KnowledgeBase) -> None:
    kb.believe(f("inRoom", "coke1", "hall"), 3.0)
    assert not kb.is_assumed(f("isPlaced", "coke1", "shelf"))


def test_assuming_what_is_already_believed_adds_nothing(kb: KnowledgeBase) -> None:
    kb.assume(f("isPlaced", "cup1", "table"), Source.TOLD)
    assert not kb.is_assumed(f("isPlaced", "cup1", "table"))


def test_an_assumption_keeps_its_source(kb: KnowledgeBase) -> None:
    kb.assume(f("isNear", "ann", "shelf"), Source.GUESSED, 2.0)
    assert {(a.fact, a.source) for a in kb.assumptions()} >= {
        (f("isNear", "ann", "shelf"), Source.GUESSED)
    }


def test_a_dropped_assumption_is_gone(kb: KnowledgeBase) -> None:
    assert kb.drop_assumption(f("isPlaced", "coke1", "shelf"))
    assert kb.assumptions() == ()


# -- transactions, threads, persistence ---------------------------------------------


def test_a_failing_transaction_writes_nothing(kb: KnowledgeBase) -> None:
    before = (kb.beliefs(), kb.assumptions(), dict(kb.entities()), kb.history())
    with pytest.raises(KnowledgeBaseError), kb.transaction():
        kb.add_entity("coke")
        kb.believe(f("isPlaced", "cup1", "shelf"), 5.0)
        kb.believe(f("isPlaced", "cup1", "sideboard"), 5.0)
    assert (kb.beliefs(), kb.assumptions(), dict(kb.entities()), kb.history()) == before


def test_a_nested_transaction_rolls_back_with_the_outer_one(kb: KnowledgeBase) -> None:
    with pytest.raises(RuntimeError), kb.transaction():
        with kb.transaction():
            kb.believe(f("isPlaced", "cup1", "shelf"), 5.0)
        raise RuntimeError("later failure")
    assert kb.holds(f("isPlaced", "cup1", "table"))


def test_two_threads_can_write_through_one_kb(kb: KnowledgeBase) -> None:
    def add_cokes() -> None:
        for _ in range(20):
            kb.add_entity("coke")

    threads = [threading.Thread(target=add_cokes) for _ in range(2)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert len([e for e in kb.entities() if e.startswith("coke_")]) == 40


def test_knowledge_persists_across_reopening(tmp_path: Path) -> None:
    path = tmp_path / "kb.sqlite"
    with KnowledgeBase.from_world(parse_world(TINY), path) as first:
        first.believe(f("isPlaced", "coke1", "shelf"), 9.0)
        first.add_entity("apple")
    with KnowledgeBase(path) as second:
        assert second.holds(f("isPlaced", "coke1", "shelf"))
        assert second.add_entity("apple").id == "apple_2"
        assert second.speaker == "ann" and second.world_name == "tiny"


def test_a_new_kb_file_is_not_seeded(tmp_path: Path) -> None:
    with KnowledgeBase(tmp_path / "sub" / "kb.sqlite") as kb:
        assert kb.world_name is None and kb.entities() == {}


def test_a_file_that_is_not_a_kb_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "notes.txt"
    path.write_text("shopping list: milk, eggs\n" * 50)
    with pytest.raises(KnowledgeBaseError, match="cannot open it as a knowledge base"):
        KnowledgeBase(path)


def test_the_default_path_follows_semplan_kb(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("SEMPLAN_KB", "/data/robot.sqlite")
    assert default_kb_path() == Path("/data/robot.sqlite")


def test_the_default_path_is_under_xdg_data_home(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("SEMPLAN_KB", raising=False)
    monkeypatch.setenv("XDG_DATA_HOME", "/xdg")
    assert default_kb_path() == Path("/xdg/semplan/kb.sqlite")


# -- searched places, speaker, snapshot, history -----------------------------------


def test_searched_places_are_kept_until_cleared(kb: KnowledgeBase) -> None:
    kb.mark_searched("shelf")
    assert kb.searched() == {"shelf"}
    kb.clear_searched()
    assert kb.searched() == frozenset()


def test_only_a_person_can_be_the_speaker(kb: KnowledgeBase) -> None:
    with pytest.raises(KnowledgeBaseError, match="must be a person"):
        kb.set_speaker("table")


def test_the_snapshot_holds_beliefs_assumptions_speaker_and_searched(kb: KnowledgeBase) -> None:
    kb.mark_searched("table")
    snapshot = kb.snapshot()
    assert snapshot.speaker == "ann" and snapshot.searched == {"table"}
    assert f("isPlaced", "cup1", "table") in snapshot.believed_facts()
    assert f("isPlaced", "coke1", "shelf") in snapshot.assumed_facts()
    assert snapshot.is_a("coke1", "drink")


def test_the_history_tells_what_replaced_a_belief(kb: KnowledgeBase) -> None:
    kb.believe(f("isPlaced", "cup1", "shelf"), 12.0)
    forgotten = [h for h in kb.history() if h.event is Event.FORGOTTEN]
    assert forgotten[0].fact == f("isPlaced", "cup1", "table")
    assert forgotten[0].time == 12.0 and "isPlaced(cup1,shelf)" in forgotten[0].detail


def test_the_history_returns_the_latest_entries_oldest_first(kb: KnowledgeBase) -> None:
    kb.believe(f("isNear", "robot", "ann"), 1.0)
    kb.believe(f("isNear", "robot", "table"), 2.0)
    times = [h.time for h in kb.history(2)]
    assert times == sorted(times) and times[-1] == 2.0


def test_the_listing_marks_beliefs_and_assumptions(kb: KnowledgeBase) -> None:
    text = kb.describe()
    assert "seen     isPlaced(cup1,table)  t=0" in text
    assert "assumed  isPlaced(coke1,shelf)  (told)" in text
