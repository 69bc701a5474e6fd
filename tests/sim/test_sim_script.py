"""Scripted changes and faults: loaded from plain data, checked against the world."""

from __future__ import annotations

import pytest
from sim_worlds import COKE, CUP, MARY, world

from sim.script import Do, ScriptError, When, load_script


def test_the_documented_event_forms_load() -> None:
    script = load_script(
        [
            {"when": {"arrive": "cupboard"}, "do": "remove", "object": "coke1"},
            {"when": {"step": 3}, "do": "move", "object": "coke1", "to": "kitchen_table"},
            {"do": "fail_grasp", "object": "cup1", "times": 2},
            {"do": "block", "door": "door_sk"},
            {
                "when": {"arrive": "kitchen_table"},
                "do": "add",
                "object": {"id": "beer2", "type": "beer", "on": "desk"},
            },
        ],
        world(CUP, COKE),
    )
    kinds = [e.do for e in script.events]
    assert kinds == [Do.REMOVE, Do.MOVE, Do.FAIL_GRASP, Do.BLOCK, Do.ADD]
    assert script.events[1].trigger.when is When.STEP
    assert script.grasp_failures("cup1") == 2
    assert script.blocked_doors() == {"door_sk"}


def test_an_event_naming_no_object_is_an_error_with_its_number() -> None:
    with pytest.raises(ScriptError, match=r"script event 2: no object 'coke9'"):
        load_script(
            [{"do": "block", "door": "door_sk"}, {"do": "remove", "object": "coke9"}],
            world(COKE),
        )


def test_a_person_named_under_object_is_moved_as_the_person() -> None:
    script = load_script(
        [{"do": "move", "object": "mary", "to": "desk"}], world(COKE, people=(MARY,))
    )
    assert script.events[0].is_person and script.events[0].target == "mary"


def test_a_thing_named_under_person_is_an_error_that_says_how_to_write_it() -> None:
    with pytest.raises(ScriptError, match=r"'coke1' is a thing, not a person: write `object"):
        load_script([{"do": "move", "person": "coke1", "to": "desk"}], world(COKE))


def test_a_block_of_a_missing_door_is_an_error() -> None:
    with pytest.raises(ScriptError, match="no door 'door_x'"):
        load_script([{"do": "block", "door": "door_x"}], world())


def test_an_unknown_action_is_an_error_listing_the_known_ones() -> None:
    with pytest.raises(ScriptError, match="must be one of move, remove, add"):
        load_script([{"do": "explode", "object": "coke1"}], world(COKE))


def test_a_standing_fault_with_a_trigger_is_an_error() -> None:
    with pytest.raises(ScriptError, match="standing fault"):
        load_script([{"when": {"step": 1}, "do": "fail_grasp", "object": "coke1"}], world(COKE))


def test_adding_an_object_whose_id_exists_is_an_error() -> None:
    with pytest.raises(ScriptError, match="already exists"):
        load_script(
            [{"do": "add", "object": {"id": "coke1", "type": "coke", "on": "desk"}}], world(COKE)
        )


def test_moving_an_object_onto_a_missing_place_is_an_error() -> None:
    with pytest.raises(ScriptError, match="no furniture 'roof'"):
        load_script([{"do": "move", "object": "coke1", "to": "roof"}], world(COKE))


def test_an_arrival_at_an_unknown_place_is_an_error() -> None:
    with pytest.raises(ScriptError, match="`arrive` names no room"):
        load_script(
            [{"when": {"arrive": "garage"}, "do": "remove", "object": "coke1"}], world(COKE)
        )


def test_a_later_event_may_name_an_object_an_earlier_one_adds() -> None:
    script = load_script(
        [
            {"do": "add", "object": {"id": "beer2", "type": "beer", "on": "desk"}},
            {"do": "fail_grasp", "object": "beer2"},
        ],
        world(),
    )
    assert script.grasp_failures("beer2") == 1
