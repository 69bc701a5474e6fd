"""Each skill in DIRECT mode: it really runs in pybullet and says how it went."""

from __future__ import annotations

import math
import threading

from sim_worlds import APPLES, BOWL, COKE, CUP, MARY, MakeSim, world

from kb.robot import ObjectRef, SkillStatus, Step

TO_KITCHEN = Step("moveIn", ("kitchen", "study", "door_sk"))
TO_CUPBOARD = Step("moveTo", ("cupboard", "kitchen"))
TO_TABLE = Step("moveTo", ("kitchen_table", "kitchen"))


def test_move_in_drives_through_the_door_into_the_other_room(make_sim: MakeSim) -> None:
    sim = make_sim(world())
    outcome = sim.execute(TO_KITCHEN, timeout_s=60)
    assert outcome.status is SkillStatus.SUCCEEDED
    assert sim.room == "kitchen"
    assert sim.world.room_at(sim.body.pose[:2]) == "kitchen"


def test_move_in_through_a_closed_door_is_refused(make_sim: MakeSim) -> None:
    outcome = make_sim(world(door_open=False)).execute(TO_KITCHEN, timeout_s=60)
    assert outcome.status is SkillStatus.REFUSED
    assert "closed" in outcome.reason


def test_open_door_opens_it_and_then_the_robot_can_pass(make_sim: MakeSim) -> None:
    sim = make_sim(world(door_open=False))
    assert sim.execute(Step("openDoor", ("door_sk", "study")), timeout_s=60).ok
    assert sim.execute(TO_KITCHEN, timeout_s=60).ok


def test_a_blocked_doorway_fails_the_move_with_the_reason(make_sim: MakeSim) -> None:
    sim = make_sim(world(), [{"do": "block", "door": "door_sk"}])
    outcome = sim.execute(TO_KITCHEN, timeout_s=60)
    assert outcome.status is SkillStatus.FAILED
    assert "door_sk is blocked" in outcome.reason
    assert sim.room == "study"


def test_move_to_furniture_of_another_room_is_refused(make_sim: MakeSim) -> None:
    outcome = make_sim(world()).execute(Step("moveTo", ("cupboard", "study")), timeout_s=60)
    assert outcome.status is SkillStatus.REFUSED
    assert "cupboard is in kitchen" in outcome.reason


def test_move_to_a_person_stops_next_to_them(make_sim: MakeSim) -> None:
    sim = make_sim(world(people=(MARY,)))
    sim.execute(TO_KITCHEN, timeout_s=60)
    assert sim.execute(Step("moveTo", ("mary", "kitchen")), timeout_s=60).ok
    assert sim.near == "mary"


def test_pickup_lifts_the_object_into_the_gripper(make_sim: MakeSim) -> None:
    sim = make_sim(world(BOWL))
    outcome = sim.execute(Step("pickup", ("bowl1", "desk", "hand")), timeout_s=60)
    assert outcome.status is SkillStatus.SUCCEEDED, outcome.reason
    assert sim.holding == {"hand": "bowl1"}
    assert sim.house.resting_on("bowl1") is None
    assert math.dist(sim.house.position("bowl1"), sim.body.tool_position()) < 0.1


def test_pickup_from_a_place_the_robot_is_not_near_is_refused(make_sim: MakeSim) -> None:
    outcome = make_sim(world(CUP)).execute(
        Step("pickup", ("cup1", "kitchen_table", "hand")), timeout_s=60
    )
    assert outcome.status is SkillStatus.REFUSED
    assert "not at kitchen_table" in outcome.reason


def test_pickup_with_a_full_gripper_is_refused(make_sim: MakeSim) -> None:
    sim = make_sim(world(CUP, COKE))
    for step in (TO_KITCHEN, TO_CUPBOARD, Step("pickup", ("coke1", "cupboard", "hand"))):
        assert sim.execute(step, timeout_s=60).ok
    sim.execute(TO_TABLE, timeout_s=60)
    outcome = sim.execute(Step("pickup", ("cup1", "kitchen_table", "hand")), timeout_s=60)
    assert outcome.status is SkillStatus.REFUSED
    assert "already holds coke" in outcome.reason


def test_a_grasp_scripted_to_fail_twice_slips_twice_then_holds(make_sim: MakeSim) -> None:
    sim = make_sim(world(BOWL), [{"do": "fail_grasp", "object": "bowl1", "times": 2}])
    pick = Step("pickup", ("bowl1", "desk", "hand"))
    first, second, third = (sim.execute(pick, timeout_s=60) for _ in range(3))
    assert [first.status, second.status] == [SkillStatus.FAILED, SkillStatus.FAILED]
    assert "slipped" in first.reason
    assert third.status is SkillStatus.SUCCEEDED


def test_pickup_by_description_takes_the_matching_one_of_similar_objects(
    make_sim: MakeSim,
) -> None:
    sim = make_sim(world(APPLES))
    sim.execute(TO_KITCHEN, timeout_s=60)
    sim.execute(TO_TABLE, timeout_s=60)
    ref = ObjectRef("apple_7", "apple", size="big")
    outcome = sim.execute(Step("pickup", ("apple_7", "kitchen_table", "hand"), (ref,)), 60)
    assert outcome.ok, outcome.reason
    assert sim.holding == {"hand": "apple2"}


def test_putdown_leaves_the_object_standing_on_the_place(make_sim: MakeSim) -> None:
    sim = make_sim(world(COKE))
    for step in (TO_KITCHEN, TO_CUPBOARD, Step("pickup", ("coke1", "cupboard", "hand")), TO_TABLE):
        assert sim.execute(step, timeout_s=60).ok
    outcome = sim.execute(Step("putdown", ("coke1", "kitchen_table", "hand")), timeout_s=60)
    assert outcome.status is SkillStatus.SUCCEEDED, outcome.reason
    assert sim.house.resting_on("coke1") == "kitchen_table"
    assert sim.holding == {}


def test_give_hands_the_object_to_the_person(make_sim: MakeSim) -> None:
    sim = make_sim(world(BOWL))
    assert sim.execute(Step("pickup", ("bowl1", "desk", "hand")), timeout_s=60).ok
    assert sim.execute(Step("moveTo", ("jamie", "study")), timeout_s=60).ok
    outcome = sim.execute(Step("give", ("bowl1", "jamie", "hand")), timeout_s=60)
    assert outcome.status is SkillStatus.SUCCEEDED, outcome.reason
    assert sim.house.things["bowl1"].held_by == "jamie"


def test_the_arm_turns_only_folded_up_or_high_so_it_sweeps_nothing(make_sim: MakeSim) -> None:
    sim = make_sim(world(BOWL))
    assert sim.execute(Step("pickup", ("bowl1", "desk", "hand")), timeout_s=60).ok
    assert sim.execute(Step("moveTo", ("jamie", "study")), timeout_s=60).ok
    body, wide_turns = sim.body, []
    set_arm = body.set_arm

    def watched(pose: tuple[float, float, float, float, float]) -> None:
        turning = abs(pose[0] - body.arm[0]) > 1e-6
        set_arm(pose)
        x, y, z = body.tool_position()
        sx, sy, _ = body.to_world((0.12, 0.0, 0.95))
        if turning and math.dist((x, y), (sx, sy)) > 0.3 and z < 1.2:
            wide_turns.append((round(x, 2), round(y, 2), round(z, 2)))

    body.set_arm = watched  # type: ignore[method-assign]
    assert sim.execute(Step("give", ("bowl1", "jamie", "hand")), timeout_s=60).ok
    assert wide_turns == []


def test_give_to_a_person_far_away_is_refused(make_sim: MakeSim) -> None:
    sim = make_sim(world(BOWL, people=(MARY,)))
    assert sim.execute(Step("pickup", ("bowl1", "desk", "hand")), timeout_s=60).ok
    outcome = sim.execute(Step("give", ("bowl1", "mary", "hand")), timeout_s=60)
    assert outcome.status is SkillStatus.REFUSED


def test_a_stopped_step_ends_as_stopped(make_sim: MakeSim) -> None:
    stop = threading.Event()
    stop.set()
    outcome = make_sim(world()).execute(TO_KITCHEN, timeout_s=60, stop=stop)
    assert outcome.status is SkillStatus.STOPPED


def test_a_step_past_its_time_limit_ends_as_timeout(make_sim: MakeSim) -> None:
    outcome = make_sim(world()).execute(TO_KITCHEN, timeout_s=0.5)
    assert outcome.status is SkillStatus.TIMEOUT


def test_an_unknown_action_is_refused_with_its_name(make_sim: MakeSim) -> None:
    outcome = make_sim(world()).execute(Step("fly", ("kitchen",)), timeout_s=60)
    assert outcome.status is SkillStatus.REFUSED
    assert "fly" in outcome.reason


def test_picking_one_object_leaves_its_neighbours_where_they_were(make_sim: MakeSim) -> None:
    sim = make_sim(world(CUP, APPLES))
    sim.execute(TO_KITCHEN, 60)
    sim.execute(TO_TABLE, 60)
    before = {t: sim.house.position(t) for t in ("apple1", "apple2")}
    assert sim.execute(Step("pickup", ("cup1", "kitchen_table", "hand")), 60).ok
    assert sim.execute(Step("putdown", ("cup1", "kitchen_table", "hand")), 60).ok
    after = {t: sim.house.position(t) for t in ("apple1", "apple2")}
    assert all(math.dist(before[t], after[t]) < 0.01 for t in before)
