"""World files: the default house loads; every invalid world is refused with file:line."""

from __future__ import annotations

from pathlib import Path

import pytest
from kb_worlds import TINY, line_of, tiny, write

from kb.facts import Fact, Pred
from kb.snapshot import Source
from kb.world import WorldError, default_world_path, load_world, parse_world

HOSTILE = "coke). #program base. :- ."


def refusal(text: str) -> WorldError:
    with pytest.raises(WorldError) as caught:
        parse_world(text, source="w.yaml")
    return caught.value


def test_the_default_house_loads_with_the_papers_rooms_and_people() -> None:
    world = load_world()
    assert {r.id for r in world.rooms} >= {"study", "kitchen", "living_room", "bedroom"}
    assert {p.id for p in world.truth.people} == {"jamie", "mary", "james", "alex", "lisa"}
    assert world.speaker == "jamie"
    assert world.path == default_world_path()


def test_the_default_house_knows_less_than_the_truth() -> None:
    world = load_world()
    known = {o.id for o in world.knowledge.objects}
    real = {o.id for o in world.truth.objects}
    assert known < real


def test_a_tiny_world_reads_rooms_doors_furniture_and_people() -> None:
    world = parse_world(TINY)
    assert world.door("hall_den") is not None
    assert world.rooms_of_door("hall_den") == ("hall", "den")
    assert world.room_of("shelf") == "den"
    assert world.truth.person("ann") is not None
    assert world.truth.person("ann").room == "hall"  # type: ignore[union-attr]


def test_a_persons_room_comes_from_the_furniture_they_are_near() -> None:
    ann = parse_world(TINY).truth.person("ann")
    assert ann is not None and ann.room == "hall" and ann.near == "table"


def test_assumptions_are_read_as_facts_with_their_source() -> None:
    world = parse_world(TINY)
    assumption = world.assumptions[0]
    assert assumption.fact == Fact(Pred.IS_PLACED, ("coke1", "shelf"))
    assert assumption.source is Source.TOLD


def test_the_robot_defaults_to_one_gripper_called_hand() -> None:
    assert parse_world(TINY).truth.robot.grippers == ("hand",)


def test_a_missing_knowledge_robot_is_the_true_robot() -> None:
    text = tiny("knowledge:\n  robot: {room: hall, near: table}\n", "knowledge:\n")
    world = parse_world(text)
    assert world.knowledge.robot == world.truth.robot


def test_a_similar_object_is_perceived_by_its_type() -> None:
    cup = parse_world(TINY).truth.object("cup1")
    assert cup is not None and cup.perception_label == "cup"


def test_the_error_names_the_file_and_the_line(tmp_path: Path) -> None:
    text = tiny("type: cup, on: table", "type: teapot, on: table")
    path = write(tmp_path, text)
    with pytest.raises(WorldError) as caught:
        load_world(path)
    assert str(caught.value).startswith(f"{path}:{line_of(text, 'teapot')}:")
    assert "teapot" in str(caught.value)


def test_a_missing_file_is_a_world_error(tmp_path: Path) -> None:
    with pytest.raises(WorldError, match="cannot read"):
        load_world(tmp_path / "nowhere.yaml")


def test_malformed_yaml_is_refused_with_its_line() -> None:
    text = tiny("    - {id: den, x: [4, 8], y: [0, 4]}", "    - {id: den, x: [4, 8], y: [0, 4]")
    error = refusal(text)
    assert "not valid YAML" in str(error) and error.line is not None


def test_an_empty_file_is_refused() -> None:
    assert "empty" in str(refusal(""))


def test_an_unknown_key_is_refused_at_its_line() -> None:
    text = tiny("colour: red, size: small", "colour: red, flavour: cherry")
    error = refusal(text)
    assert error.line == line_of(text, "flavour") and "flavour" in error.reason


def test_a_key_given_twice_is_refused() -> None:
    assert "twice" in str(refusal(tiny("seed: 3", "seed: 3\nseed: 4")))


def test_a_wrong_type_of_value_is_refused() -> None:
    text = tiny("open: true", "open: maybe")
    error = refusal(text)
    assert error.line == line_of(text, "maybe") and "true or false" in error.reason


def test_a_number_where_a_pair_is_needed_is_refused() -> None:
    text = tiny("at: [4, 2]", "at: 4")
    assert "2 numbers" in refusal(text).reason


@pytest.mark.parametrize(
    "old",
    ["{id: cup1,", "{id: table,", "{id: hall,", "{id: ann,", "{id: hall_den,"],
    ids=["object", "furniture", "room", "person", "door"],
)
def test_a_hostile_id_is_refused(old: str) -> None:
    text = tiny(old, '{id: "' + HOSTILE + '",')
    error = refusal(text)
    assert "not a valid id" in error.reason and error.line == line_of(text, HOSTILE)


@pytest.mark.parametrize(
    ("old", "new"),
    [
        ("colour: red, size", f'colour: "{HOSTILE}", size'),
        ("size: small}", f'size: "{HOSTILE}"}}'),
        ("type: coke, on: shelf", f'type: coke, on: "{HOSTILE}"'),
        ("gender: female, near: table", f'gender: female, near: "{HOSTILE}"'),
        ("speaker: ann", f'speaker: "{HOSTILE}"'),
    ],
    ids=["colour", "size", "on", "near", "speaker"],
)
def test_a_hostile_reference_is_refused(old: str, new: str) -> None:
    text = tiny(old, new)
    error = refusal(text)
    assert "not a valid id" in error.reason and error.line == line_of(text, HOSTILE)


def test_a_hostile_type_is_refused() -> None:
    assert "not a valid id" in refusal(tiny("type: cup,", f'type: "{HOSTILE}",')).reason


def test_a_hostile_assumption_argument_is_refused() -> None:
    text = tiny("[isPlaced, coke1, shelf]", f'[isPlaced, "{HOSTILE}", shelf]')
    assert "not a valid id" in refusal(text).reason


def test_a_hostile_predicate_is_refused() -> None:
    text = tiny("[isPlaced, coke1, shelf]", f'["{HOSTILE}", coke1, shelf]')
    assert "unknown predicate" in refusal(text).reason


def test_a_duplicate_id_is_refused() -> None:
    text = tiny("{id: coke1,", "{id: cup1,")
    error = refusal(text)
    assert "duplicate id 'cup1'" in error.reason and error.line == line_of(
        text, "{id: cup1, type: coke"
    )


def test_an_object_may_not_share_an_id_with_furniture() -> None:
    assert "duplicate" in refusal(tiny("{id: coke1,", "{id: table,")).reason


def test_an_unknown_furniture_type_is_refused() -> None:
    assert "furniture type" in refusal(tiny("type: shelf,", "type: coke,")).reason


def test_furniture_outside_its_room_is_refused() -> None:
    text = tiny("room: den, at: [7, 1]", "room: den, at: [7.8, 1]")
    error = refusal(text)
    assert "does not fit inside room 'den'" in error.reason
    assert error.line == line_of(text, "7.8")


def test_overlapping_furniture_is_refused() -> None:
    text = tiny(
        "room: den, at: [7, 1], size: [1, 0.5, 1.5]}",
        "room: hall, at: [1.5, 1], size: [1, 0.5, 1.5]}",
    )
    assert "overlaps furniture 'table'" in refusal(text).reason


def test_overlapping_rooms_are_refused() -> None:
    assert (
        "overlaps room 'hall'" in refusal(tiny("id: den, x: [4, 8]", "id: den, x: [3, 8]")).reason
    )


def test_a_door_between_rooms_that_do_not_touch_is_refused() -> None:
    text = tiny("id: den, x: [4, 8]", "id: den, x: [5, 8]").replace("at: [4, 2]", "at: [5, 2]")
    assert "share no wall" in refusal(text).reason


def test_a_door_off_the_shared_wall_is_refused() -> None:
    text = tiny("at: [4, 2]", "at: [4, 6]")
    error = refusal(text)
    assert "not on the wall" in error.reason and error.line == line_of(text, "at: [4, 6]")


def test_a_door_into_an_unknown_room_is_refused() -> None:
    assert (
        "unknown room 'attic'" in refusal(tiny("rooms: [hall, den]", "rooms: [hall, attic]")).reason
    )


def test_an_object_on_a_missing_place_is_refused() -> None:
    text = tiny("type: coke, on: shelf", "type: coke, on: sideboard")
    error = refusal(text)
    assert "unknown place 'sideboard'" in error.reason and error.line == line_of(text, "sideboard")


def test_an_object_on_furniture_without_placement_is_refused() -> None:
    text = tiny("size: [1, 0.5, 1.5]}", "size: [1, 0.5, 1.5], placement: false}")
    assert "where nothing can be put" in refusal(text).reason


def test_an_object_both_on_and_held_is_refused() -> None:
    text = tiny("type: coke, on: shelf", "type: coke, on: shelf, held_by: ann")
    assert "both" in refusal(text).reason


def test_an_object_held_by_a_stranger_is_refused() -> None:
    assert (
        "unknown 'bob'" in refusal(tiny("type: coke, on: shelf", "type: coke, held_by: bob")).reason
    )


def test_an_object_position_off_its_furniture_is_refused() -> None:
    assert "is not on 'shelf'" in refusal(tiny("on: shelf}", "on: shelf, at: [1, 1]}")).reason


def test_a_person_near_something_missing_is_refused() -> None:
    text = tiny("gender: female, near: table}", "gender: female, near: piano}")
    error = refusal(text)
    assert "unknown place 'piano'" in error.reason and error.line == line_of(text, "piano")


def test_a_person_near_furniture_in_another_room_is_refused() -> None:
    text = tiny("gender: female, near: table}", "gender: female, room: den, near: table}")
    assert "which is in 'hall'" in refusal(text).reason


def test_an_unknown_gender_is_refused() -> None:
    assert "gender 'robot'" in refusal(tiny("gender: female, near", "gender: robot, near")).reason


def test_a_speaker_who_is_not_a_person_is_refused() -> None:
    text = tiny("speaker: ann", "speaker: bob")
    error = refusal(text)
    assert "speaker 'bob'" in error.reason and error.line == line_of(text, "bob")


def test_an_assumption_with_the_wrong_arity_is_refused() -> None:
    assert (
        "takes 2 arguments" in refusal(tiny("[isPlaced, coke1, shelf]", "[isPlaced, cup1]")).reason
    )


def test_an_assumption_about_an_unknown_thing_is_refused() -> None:
    text = tiny("[isPlaced, coke1, shelf]", "[isPlaced, bowl1, shelf]")
    assert "unknown thing 'bowl1'" in refusal(text).reason


def test_an_assumption_with_an_unknown_source_is_refused() -> None:
    assert "unknown source" in refusal(tiny("source: told", "source: rumour")).reason


def test_an_object_known_with_another_type_than_in_truth_is_refused() -> None:
    text = tiny("{id: cup1, type: cup, on: table, colour: red}", "{id: cup1, type: mug, on: table}")
    assert "is a cup in truth but a mug" in refusal(text).reason


def test_a_knowledge_robot_with_another_id_is_refused() -> None:
    text = tiny("knowledge:\n  robot: {room: hall", "knowledge:\n  robot: {id: kejia, room: hall")
    assert "not 'kejia'" in refusal(text).reason


def test_an_object_may_not_share_an_id_with_a_gripper() -> None:
    assert (
        "duplicate id 'hand'"
        in refusal(tiny("{id: coke1, type: coke, on", "{id: hand, type: coke, on")).reason
    )


def test_a_person_may_not_share_an_id_with_a_door() -> None:
    assert (
        "duplicate id 'hall_den'"
        in refusal(
            tiny(
                "{id: ann, name: Ann, gender: female, near",
                "{id: hall_den, name: Ann, gender: female, near",
            ).replace("speaker: ann", "speaker: hall_den")
        ).reason
    )


def test_a_labelled_object_the_robot_knows_is_known_by_what_perception_calls_it() -> None:
    from kb.observations import perception_label
    from kb.seed import seed_of

    entities = {e.id: e for e in seed_of(load_world()).entities}
    # the world labels Mary's book "marys_book": perception names it so, and the robot
    # must describe it so to find it (not as any "book")
    assert perception_label(entities["marys_book"]) == "marys_book"
    assert perception_label(entities["book1"]) == "book"
