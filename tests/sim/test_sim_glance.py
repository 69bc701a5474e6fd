"""Glances while driving: a place whose whole top is in view, near enough, is searched."""

from __future__ import annotations

import math

from sim_worlds import COKE, CUP, MakeSim, world

from kb.robot import Observation, Step
from sim.engine import Sim
from sim.perception import SEARCH_RANGE

TO_KITCHEN = Step("moveIn", ("kitchen", "study", "door_sk"))
TO_CUPBOARD = Step("moveTo", ("cupboard", "kitchen"))
TO_TABLE = Step("moveTo", ("kitchen_table", "kitchen"))


def in_passing(sim: Sim, *steps: Step) -> list[Observation]:
    """Return the observations made on the way, before each step's arrival."""
    seen: list[Observation] = []
    for step in steps:
        seen.extend(o for o in sim.execute(step, 60).observations if o.robot_near is None)
    return seen


def look_at_table_from(sim: Sim, distance: float) -> tuple[str, ...]:
    """Stand ``distance`` m west of the kitchen table's centre, look at it, return searched."""
    sim.room = "kitchen"
    sim.body.set_base((6.0 - distance, 2.6, 0.0))
    target = (6.0, 2.6, 0.75)
    return sim.camera.look(sim.body.point_head(target), target, "kitchen").searched


def test_driving_past_a_place_searches_it_before_the_robot_gets_there(make_sim: MakeSim) -> None:
    sim = make_sim(world(CUP))
    passing = in_passing(sim, TO_KITCHEN, TO_TABLE, TO_CUPBOARD)
    assert any("cupboard" in o.searched for o in passing)


def test_a_place_searched_in_passing_shows_what_is_on_it(make_sim: MakeSim) -> None:
    sim = make_sim(world(COKE))
    passing = [
        o for o in in_passing(sim, TO_KITCHEN, TO_TABLE, TO_CUPBOARD) if "cupboard" in o.searched
    ]
    assert passing
    assert all(any(d.label == "coke" and d.on == "cupboard" for d in o.detections) for o in passing)


def test_an_object_removed_from_a_place_is_missed_there_in_passing(make_sim: MakeSim) -> None:
    sim = make_sim(world(COKE), [{"do": "remove", "object": "coke1"}])
    passing = [
        o for o in in_passing(sim, TO_KITCHEN, TO_TABLE, TO_CUPBOARD) if "cupboard" in o.searched
    ]
    assert passing and all("coke" not in [d.label for d in o.detections] for o in passing)


def test_a_top_seen_from_near_is_searched(make_sim: MakeSim) -> None:
    assert "kitchen_table" in look_at_table_from(make_sim(world()), 1.2)


def test_a_top_farther_than_the_search_range_is_not_searched(make_sim: MakeSim) -> None:
    far = SEARCH_RANGE + 0.2
    assert math.dist((6.0 - far, 2.6), (6.0, 2.6)) > SEARCH_RANGE
    assert "kitchen_table" not in look_at_table_from(make_sim(world()), far)


def test_a_top_hidden_behind_a_person_is_not_searched(make_sim: MakeSim) -> None:
    person = "    - {id: mary, name: Mary, gender: female, room: kitchen, near: kitchen_table}"
    sim = make_sim(world(people=(person,)))
    sim.house.move_person("mary", "kitchen_table")
    mx, my, _ = sim.house.position("mary")
    sim.room = "kitchen"
    # Stand so that Mary is between the eye and the table's centre, close to her.
    heading = math.atan2(2.6 - my, 6.0 - mx)
    sim.body.set_base((mx - 0.6 * math.cos(heading), my - 0.6 * math.sin(heading), heading))
    target = (6.0, 2.6, 0.75)
    look = sim.camera.look(sim.body.point_head(target), target, "kitchen", "kitchen_table")
    assert "kitchen_table" not in look.searched
