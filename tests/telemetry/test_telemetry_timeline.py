"""The recording's clock goes on across a new house instead of restarting at 0."""

from __future__ import annotations

import pytest

from chatbot.telemetry.timeline import NEW_HOUSE_GAP_S, Clock


def test_frames_of_one_house_move_the_clock_to_their_time() -> None:
    clock = Clock()
    clock.at_frame(1.5, 1)
    assert (clock.sim_s, clock.step, clock.houses) == (1.5, 1, 1)


def test_a_new_house_goes_on_from_where_the_last_one_stopped() -> None:
    clock = Clock()
    clock.at_frame(30.0, 4)
    assert clock.at_frame(0.2, 0)
    assert clock.sim_s == pytest.approx(30.0 + NEW_HOUSE_GAP_S + 0.2)
    assert (clock.step, clock.houses) == (4, 2)


def test_a_step_the_executive_began_before_the_new_house_showed_it_counts_once() -> None:
    clock = Clock()
    clock.at_frame(30.0, 4)
    clock.begin_step()  # the new house's first step, announced before its first frame
    clock.at_frame(0.1, 1)
    clock.at_frame(5.0, 2)
    assert clock.step == 6


def test_tasks_are_counted_from_one() -> None:
    clock = Clock()
    clock.begin_task()
    assert clock.task == 1
