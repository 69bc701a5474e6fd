"""The house geometry: walls with doorways, object and people spots, what is refused."""

from __future__ import annotations

import dataclasses
import math

import pytest
from sim_worlds import APPLES, BOOK, BOWL, CUP, MakeSim, world

from kb.worldspec import DoorSpec, FurnitureSpec, ObjectSpec, RoomSpec
from sim import layout
from sim.layout import SimError


def test_the_wall_between_two_rooms_has_a_gap_at_the_door() -> None:
    walls = [w for w in layout.walls_of(world()) if abs(w.centre[0] - 4.0) < 1e-6]
    covered = [(w.centre[1] - w.half[1], w.centre[1] + w.half[1]) for w in walls]
    assert not any(low < 2.0 < high for low, high in covered)
    assert any(high == pytest.approx(2.0 - layout.DOOR_WIDTH / 2) for _, high in covered)


def test_a_doorway_too_wide_for_its_wall_is_refused() -> None:
    base = world()
    door = dataclasses.replace(base.doors[0], at=(4.0, 0.2))
    with pytest.raises(SimError, match="does not fit"):
        layout.check_doors(dataclasses.replace(base, doors=(door,)))


def test_furniture_standing_in_a_doorway_is_refused() -> None:
    base = world()
    crate = FurnitureSpec("crate", "cupboard", "study", (3.6, 2.0), (0.5, 0.5, 0.5))
    with pytest.raises(SimError, match="crate stands in front of door"):
        layout.check_doors(dataclasses.replace(base, furniture=(*base.furniture, crate)))


def test_objects_on_one_surface_do_not_overlap() -> None:
    w = world(CUP, APPLES)
    table = w.furniture_by_id("kitchen_table")
    assert table is not None
    objects = [o for o in w.truth.objects if o.on == "kitchen_table"]
    spots = layout.object_spots(w, table, objects)
    assert all(math.dist(a, b) > 0.08 for i, a in enumerate(spots) for b in spots[i + 1 :])


def test_object_spots_are_the_same_for_the_same_seed() -> None:
    w = world(BOWL, BOOK)
    desk = w.furniture_by_id("desk")
    assert desk is not None
    objects = list(w.truth.objects)
    assert layout.object_spots(w, desk, objects) == layout.object_spots(w, desk, objects)


def test_a_surface_too_small_for_its_objects_is_refused() -> None:
    w = world()
    desk = w.furniture_by_id("desk")
    assert desk is not None
    bowls = [ObjectSpec(f"bowl{i}", "bowl", "desk", None, "big", None, None) for i in range(30)]
    with pytest.raises(SimError, match="does not fit on desk"):
        layout.object_spots(w, desk, bowls)


def test_a_place_no_robot_can_stand_at_is_refused_for_objects() -> None:
    w = world()
    boxed_in = FurnitureSpec("shelf", "shelf", "study", (0.3, 3.7), (0.6, 0.6, 1.0))
    w = dataclasses.replace(
        w,
        furniture=(
            *w.furniture,
            boxed_in,
            FurnitureSpec("chest", "cupboard", "study", (1.0, 3.7), (0.8, 0.6, 0.5)),
            FurnitureSpec("box", "cupboard", "study", (0.3, 3.0), (0.6, 0.8, 0.5)),
        ),
    )
    book = ObjectSpec("book1", "book", "shelf", None, None, None, None)
    with pytest.raises(SimError, match="no side a robot can stand at"):
        layout.object_spots(w, boxed_in, [book])


def test_a_person_stands_clear_of_the_middle_of_the_robots_side() -> None:
    w = world()
    desk = w.furniture_by_id("desk")
    assert desk is not None
    best = layout.sides_of(w, desk)[0]
    robot = layout.approach_pose(best)
    spot = layout.person_spot(w, "desk", [])
    assert math.dist(spot, robot[:2]) > layout.ROBOT_RADIUS + layout.PERSON_RADIUS


def test_an_object_on_a_place_that_is_not_furniture_is_refused(make_sim: MakeSim) -> None:
    base = world()
    ghost = ObjectSpec("cup9", "cup", "attic", None, None, None, None)
    with pytest.raises(SimError, match="cup9 is on 'attic', which is no furniture"):
        make_sim(dataclasses.replace(base, truth=dataclasses.replace(base.truth, objects=(ghost,))))


def test_a_door_between_rooms_that_do_not_touch_is_refused() -> None:
    base = world()
    far = RoomSpec("attic", (10.0, 12.0), (10.0, 12.0))
    door = DoorSpec("door_x", ("study", "attic"), (4.0, 2.0), True)
    bad = dataclasses.replace(base, rooms=(*base.rooms, far), doors=(*base.doors, door))
    with pytest.raises(SimError, match="do not touch"):
        layout.check_doors(bad)


def test_overlapping_furniture_is_refused() -> None:
    base = world()
    chair = FurnitureSpec("chair", "chair", "study", (1.2, 0.6), (0.5, 0.5, 0.5))
    with pytest.raises(SimError, match="desk and chair overlap"):
        layout.check_world(dataclasses.replace(base, furniture=(*base.furniture, chair)))


def test_furniture_sticking_out_of_its_room_is_refused() -> None:
    base = world()
    bench = FurnitureSpec("bench", "sofa", "study", (3.9, 3.0), (0.6, 0.6, 0.5))
    with pytest.raises(SimError, match="bench does not fit inside its room"):
        layout.check_world(dataclasses.replace(base, furniture=(*base.furniture, bench)))
