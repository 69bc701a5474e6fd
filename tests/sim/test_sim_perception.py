"""What the robot sees: detections, searched places, scripted changes, flowing observations."""

from __future__ import annotations

import dataclasses

from sim_worlds import APPLES, BOOK, COKE, CUP, MARY, MakeSim, world

from kb.robot import ObjectRef, Observation, SkillStatus, Step
from kb.worldspec import ObjectSpec
from sim.engine import Sim
from sim.scene import SceneFrame
from sim.shapes import COLOURS, nearest_colour

TO_KITCHEN = Step("moveIn", ("kitchen", "study", "door_sk"))
TO_CUPBOARD = Step("moveTo", ("cupboard", "kitchen"))
TO_TABLE = Step("moveTo", ("kitchen_table", "kitchen"))


def labels(observation: Observation) -> list[str]:
    return [d.label for d in observation.detections]


def test_a_specific_object_is_detected_by_its_own_label(make_sim: MakeSim) -> None:
    outcome = make_sim(world(BOOK)).execute(Step("findObj", ("marys_book", "desk")), 60)
    assert outcome.status is SkillStatus.SUCCEEDED
    (book,) = [d for d in outcome.observations[-1].detections if d.type == "book"]
    assert (book.label, book.on, book.room) == ("marys_book", "desk", "study")


OWNED_BOOK = BOOK.replace("label: marys_book", "label: marys_book, owner: mary")


def test_a_personal_thing_shows_whose_it_is(make_sim: MakeSim) -> None:
    sim = make_sim(world(OWNED_BOOK, people=(MARY,)))
    outcome = sim.execute(Step("findObj", ("marys_book", "desk")), 60)
    (book,) = [d for d in outcome.observations[-1].detections if d.type == "book"]
    assert book.owner == "mary"


def test_someones_thing_is_found_by_kind_and_owner(make_sim: MakeSim) -> None:
    sim = make_sim(world(OWNED_BOOK, people=(MARY,)))
    hers = Step("findObj", ("book_1", "desk"), (ObjectRef("book_1", "book", owner="mary"),))
    anyones = Step("findObj", ("book_1", "desk"), (ObjectRef("book_1", "book"),))
    jamies = Step("findObj", ("book_1", "desk"), (ObjectRef("book_1", "book", owner="jamie"),))
    assert sim.execute(hers, 60).status is SkillStatus.SUCCEEDED
    assert sim.execute(anyones, 60).status is SkillStatus.FAILED  # a personal thing
    assert sim.execute(jamies, 60).status is SkillStatus.FAILED


def test_similar_objects_share_a_label_and_differ_by_size(make_sim: MakeSim) -> None:
    sim = make_sim(world(APPLES))
    sim.execute(TO_KITCHEN, 60)
    sim.execute(TO_TABLE, 60)
    outcome = sim.execute(Step("findObj", ("apple1", "kitchen_table")), 60)
    apples = [d for d in outcome.observations[-1].detections if d.type == "apple"]
    assert [d.label for d in apples] == ["apple", "apple"]
    assert sorted(d.size or "" for d in apples) == ["big", "small"]


def test_colour_is_read_from_the_pixels(make_sim: MakeSim) -> None:
    sim = make_sim(world(COKE))
    sim.execute(TO_KITCHEN, 60)
    sim.execute(TO_CUPBOARD, 60)
    outcome = sim.execute(Step("findObj", ("coke1", "cupboard")), 60)
    (coke,) = [d for d in outcome.observations[-1].detections if d.label == "coke"]
    assert coke.colour == "red"


def test_a_face_in_shade_keeps_its_colour() -> None:
    # the red book's spine seen from the door renders at 0.6 of its colour: still red
    for name in ("red", "green", "blue", "orange", "brown", "white", "grey", "black"):
        shaded = tuple(0.6 * c for c in COLOURS[name][:3])
        assert nearest_colour((shaded[0], shaded[1], shaded[2])) == name


def test_grey_in_full_light_is_not_white_in_shade() -> None:
    grey = COLOURS["grey"]
    assert nearest_colour((grey[0], grey[1], grey[2])) == "grey"


def test_find_obj_reports_an_absent_object_and_the_place_as_searched(make_sim: MakeSim) -> None:
    sim = make_sim(world(CUP, COKE))
    sim.execute(TO_KITCHEN, 60)
    sim.execute(TO_TABLE, 60)
    outcome = sim.execute(Step("findObj", ("coke1", "kitchen_table")), 60)
    assert outcome.status is SkillStatus.FAILED
    assert "no small red coke on kitchen_table" in outcome.reason
    last = outcome.observations[-1]
    assert "kitchen_table" in last.searched
    assert labels(last) == ["cup"]


def test_a_scripted_removal_is_seen_on_arrival(make_sim: MakeSim) -> None:
    events = [{"when": {"arrive": "cupboard"}, "do": "remove", "object": "coke1"}]
    sim = make_sim(world(COKE), events)
    sim.execute(TO_KITCHEN, 60)
    arrival = sim.execute(TO_CUPBOARD, 60).observations[-1]
    assert "cupboard" in arrival.searched
    assert "coke" not in labels(arrival)
    assert sim.execute(Step("findObj", ("coke1", "cupboard")), 60).status is SkillStatus.FAILED


def test_a_scripted_addition_appears_where_it_was_put(make_sim: MakeSim) -> None:
    events = [
        {
            "when": {"arrive": "kitchen"},
            "do": "add",
            "object": {"id": "beer2", "type": "beer", "on": "kitchen_table", "colour": "brown"},
        }
    ]
    sim = make_sim(world(CUP), events)
    sim.execute(TO_KITCHEN, 60)
    sim.execute(TO_TABLE, 60)
    assert sim.execute(Step("findObj", ("beer2", "kitchen_table")), 60).ok


def test_a_move_at_a_step_takes_the_object_to_its_new_place(make_sim: MakeSim) -> None:
    events = [{"when": {"step": 2}, "do": "move", "object": "coke1", "to": "kitchen_table"}]
    sim = make_sim(world(COKE), events)
    sim.execute(TO_KITCHEN, 60)
    sim.execute(TO_CUPBOARD, 60)
    assert sim.execute(Step("findObj", ("coke1", "cupboard")), 60).status is SkillStatus.FAILED
    assert sim.house.resting_on("coke1") == "kitchen_table"


def test_observations_keep_flowing_while_the_robot_drives(make_sim: MakeSim) -> None:
    sim = make_sim(world())
    outcome = sim.execute(TO_KITCHEN, 60)
    times = [o.time for o in outcome.observations]
    assert len(times) >= 3
    assert times == sorted(times)
    assert [o.time for o in sim.observe()] == times
    assert sim.observe() == ()


def test_find_person_finds_someone_near_the_place(make_sim: MakeSim) -> None:
    sim = make_sim(world(people=(MARY,)))
    sim.execute(TO_KITCHEN, 60)
    sim.execute(TO_TABLE, 60)
    outcome = sim.execute(Step("findPerson", ("mary", "kitchen_table")), 60)
    assert outcome.status is SkillStatus.SUCCEEDED, outcome.reason


def test_find_person_fails_when_they_are_not_there(make_sim: MakeSim) -> None:
    sim = make_sim(world())
    sim.execute(TO_KITCHEN, 60)
    sim.execute(TO_TABLE, 60)
    outcome = sim.execute(Step("findPerson", ("jamie", "kitchen_table")), 60)
    assert outcome.status is SkillStatus.FAILED


def test_a_look_hands_its_render_and_mask_to_the_frame_sink(make_sim: MakeSim) -> None:
    frames: list[SceneFrame] = []
    sim = make_sim(world(BOOK), frame_sink=frames.append)
    sim.execute(Step("findObj", ("marys_book", "desk")), 60)
    shot = next(f.shot for f in reversed(frames) if f.shot is not None)
    assert len(shot.segmentation) == shot.width * shot.height * 4
    assert sim.house.things["marys_book"].body in dict(shot.class_names)


def test_the_same_world_gives_the_same_run(make_sim: MakeSim) -> None:
    def run(sim: Sim) -> list[object]:
        outcomes = [sim.execute(s, 60) for s in (TO_KITCHEN, TO_TABLE)]
        return [(o.status, o.reason, o.duration_s) for o in outcomes] + [sim.body.pose]

    assert run(make_sim(world(CUP))) == run(make_sim(world(CUP)))


def test_while_driving_away_the_robot_is_near_nothing(make_sim: MakeSim) -> None:
    sim = make_sim(world())
    outcome = sim.execute(TO_KITCHEN, 60)
    assert {o.robot_near for o in outcome.observations} == {None}


def test_a_person_moved_by_the_script_is_found_at_the_new_place(make_sim: MakeSim) -> None:
    events = [{"when": {"step": 1}, "do": "move", "person": "jamie", "to": "kitchen_table"}]
    sim = make_sim(world(), events)
    sim.execute(TO_KITCHEN, 60)
    sim.execute(TO_TABLE, 60)
    assert sim.execute(Step("findPerson", ("jamie", "kitchen_table")), 60).ok


def test_a_person_added_by_the_script_is_seen(make_sim: MakeSim) -> None:
    events = [
        {"when": {"arrive": "kitchen"}, "do": "add", "person": {"id": "lisa", "near": "cupboard"}}
    ]
    sim = make_sim(world(), events)
    sim.execute(TO_KITCHEN, 60)
    sim.execute(TO_CUPBOARD, 60)
    assert sim.execute(Step("findPerson", ("lisa", "cupboard")), 60).ok


def test_an_object_a_person_starts_holding_is_seen_in_their_hand(make_sim: MakeSim) -> None:
    base = world()
    cup = ObjectSpec("cup7", "cup", None, "red", "medium", None, None, held_by="jamie")
    sim = make_sim(dataclasses.replace(base, truth=dataclasses.replace(base.truth, objects=(cup,))))
    outcome = sim.execute(Step("moveTo", ("jamie", "study")), 60)
    assert outcome.ok
    look = sim.execute(Step("findPerson", ("jamie", "jamie")), 60).observations[-1]
    (seen,) = [d for d in look.detections if d.label == "cup"]
    assert seen.held_by == "jamie"


def test_a_door_in_view_is_reported_with_its_state(make_sim: MakeSim) -> None:
    sim = make_sim(world(door_open=False))
    outcome = sim.execute(Step("openDoor", ("door_sk", "study")), 60)
    assert ("door_sk", True) in outcome.observations[-1].doors
