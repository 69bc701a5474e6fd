"""The planner: shortest plans, unsolvable goals explained, time limits, safety."""

from __future__ import annotations

import threading
from collections.abc import Sequence

import clingo
import pytest
from asp_worlds import coke_on, fact, two_rooms

from asp.actions import ACTIONS, select_actions
from asp.encoding import load_domain_program
from asp.planner import Planner
from asp.request import plan_frames, problem_for
from asp.result import PlanStatus
from kb.frames import Action, Attr, Frame, FrameError, Modifier, frames_from_json
from kb.snapshot import Entity, KnowledgeSnapshot


def bring_coke(world: KnowledgeSnapshot, **planner: object) -> object:
    return plan_frames([Frame(Action.BRING, object="coke")], world, Planner(**planner))  # type: ignore[arg-type]


def test_bringing_a_known_coke_takes_the_six_steps_it_needs() -> None:
    entities, facts = coke_on("fridge", "kitchen")
    result = bring_coke(two_rooms(entities, facts))
    assert [str(s) for s in result.steps] == [  # type: ignore[attr-defined]
        "moveIn(kitchen,study,door1)",
        "moveTo(fridge,kitchen)",
        "pickup(coke1,fridge,hand)",
        "moveIn(study,kitchen,door1)",
        "moveTo(jamie,study)",
        "give(coke1,jamie,hand)",
    ]


def test_the_nearer_of_two_cokes_is_fetched() -> None:
    entities, facts = coke_on("fridge", "kitchen")
    near_e, near_f = coke_on("desk", "study", coke="coke2")
    result = bring_coke(two_rooms(entities + near_e, facts + near_f))
    assert [s.action for s in result.steps] == ["pickup", "moveTo", "give"]  # type: ignore[attr-defined]


def test_an_assumed_coke_is_found_before_it_is_picked_up() -> None:
    result = bring_coke(two_rooms())
    actions = [s.action for s in result.steps]  # type: ignore[attr-defined]
    assert actions.index("findObj") < actions.index("pickup")
    assert result.assumptions  # type: ignore[attr-defined]


def test_a_goal_that_already_holds_has_an_empty_plan() -> None:
    result = plan_frames([Frame(Action.MOVE, goal="study")], two_rooms(), Planner())
    assert result.status is PlanStatus.SOLVED
    assert result.steps == ()


def test_each_step_carries_its_facts_and_the_state_after_it() -> None:
    entities, facts = coke_on("fridge", "kitchen")
    result = bring_coke(two_rooms(entities, facts))
    pickup = result.steps[2]  # type: ignore[attr-defined]
    assert fact("isPlaced", "coke1", "fridge") in pickup.preconditions
    assert fact("inHand", "coke1", "hand") in pickup.add
    assert fact("empty", "hand") in pickup.delete
    assert fact("inHand", "coke1", "hand") in pickup.expected_state_after


def test_plans_are_no_longer_than_the_shortest_plan() -> None:
    # Two cokes for Jamie with one hand: two round trips of six steps, the first
    # pickup at the fridge found right away (no assumption needed).
    entities, facts = coke_on("fridge", "kitchen")
    more_e, more_f = coke_on("fridge", "kitchen", coke="coke2")
    frame = Frame(Action.BRING, object="coke", modifiers=(Modifier(Attr.NUMBER, "coke", 2),))
    result = plan_frames([frame], two_rooms(entities + more_e, facts + more_f), Planner())
    assert len(result.steps) == 12


def test_a_closed_door_the_robot_cannot_open_is_explained() -> None:
    entities, facts = coke_on("fridge", "kitchen")
    planner = Planner(select_actions(n for n in ACTIONS if n != "openDoor"))
    result = plan_frames(
        [Frame(Action.BRING, object="coke")], two_rooms(entities, facts, door_open=False), planner
    )
    assert result.status is PlanStatus.UNSOLVABLE
    assert "door to the kitchen from the study is closed and I cannot open it" in result.explanation


def test_a_closed_door_is_opened_when_the_robot_can() -> None:
    entities, facts = coke_on("fridge", "kitchen")
    result = bring_coke(two_rooms(entities, facts, door_open=False))
    assert result.steps[0].action == "openDoor"  # type: ignore[attr-defined]


def test_nothing_left_to_search_is_explained() -> None:
    world = two_rooms(searched=["kitchen_table", "fridge", "desk"])
    result = bring_coke(world)
    assert result.status is PlanStatus.UNSOLVABLE  # type: ignore[attr-defined]
    assert "found no coke" in result.explanation  # type: ignore[attr-defined]


def test_a_person_nobody_knows_the_place_of_is_explained() -> None:
    entities, facts = coke_on("fridge", "kitchen")
    world = two_rooms(
        entities + [("mary", "female", "Mary")], facts, searched=["desk", "kitchen_table", "fridge"]
    )
    frame = Frame(Action.GIVE, object="coke1", goal="mary")
    result = plan_frames([frame], world, Planner())
    assert result.explanation == "I don't know where Mary is."


def test_a_horizon_too_short_gives_unsolvable() -> None:
    entities, facts = coke_on("fridge", "kitchen")
    result = bring_coke(two_rooms(entities, facts), max_horizon=3)
    assert result.status is PlanStatus.UNSOLVABLE  # type: ignore[attr-defined]


def test_a_tiny_time_limit_gives_timeout() -> None:
    frame = Frame(Action.BRING, object="coke", modifiers=(Modifier(Attr.NUMBER, "coke", 3),))
    result = plan_frames([frame], two_rooms(), Planner(time_limit_s=0.001))
    assert result.status is PlanStatus.TIMEOUT


def test_an_interrupt_from_another_thread_stops_the_search() -> None:
    frame = Frame(Action.BRING, object="coke", modifiers=(Modifier(Attr.NUMBER, "coke", 10),))
    planner: Planner

    def factory(arguments: Sequence[str]) -> clingo.Control:
        control = clingo.Control(list(arguments), logger=lambda _c, _m: None)
        ground = control.ground

        def ground_then_interrupt(parts: Sequence[tuple[str, Sequence[clingo.Symbol]]]) -> None:
            ground(parts)
            if any(name == "step" for name, _ in parts):
                # while the search is under way (a timer could fire after a fast plan)
                other = threading.Thread(target=planner.interrupt)
                other.start()
                other.join()

        control.ground = ground_then_interrupt  # type: ignore[method-assign]
        return control

    planner = Planner(time_limit_s=60, control_factory=factory)
    result = planner.plan(problem_for([frame], two_rooms()))
    assert result.status is PlanStatus.TIMEOUT
    assert result.stats.interrupted


def test_hostile_strings_in_frames_never_reach_clingo() -> None:
    with pytest.raises(FrameError):
        frames_from_json([{"action": "bring", "object": "coke). #program base. :- ."}])


def spying_factory(added: list[str], controls: list[clingo.Control]):  # type: ignore[no-untyped-def]
    def factory(arguments: Sequence[str]) -> clingo.Control:
        control = clingo.Control(list(arguments), logger=lambda _c, _m: None)
        original = control.add

        def add(name: str, params: Sequence[str], program: str) -> None:
            added.append(program)
            original(name, params, program)

        control.add = add  # type: ignore[method-assign]
        controls.append(control)
        return control

    return factory


def ground_atoms(world: KnowledgeSnapshot) -> tuple[list[str], list[str]]:
    added: list[str] = []
    controls: list[clingo.Control] = []
    planner = Planner(control_factory=spying_factory(added, controls))
    result = plan_frames([Frame(Action.BRING, object="coke")], world, planner)
    assert result.status is PlanStatus.SOLVED
    return added, sorted(str(a.symbol) for a in controls[0].symbolic_atoms)


def test_hostile_display_names_leave_the_grounded_program_unchanged() -> None:
    entities, facts = coke_on("fridge", "kitchen")
    world = two_rooms(entities, facts)
    hostile = dict(world.entities)
    hostile["coke1"] = Entity("coke1", "coke", name="coke). #program base. :- .")
    hostile["jamie"] = Entity("jamie", "male", name='"} :- not a. #show.')
    bad = KnowledgeSnapshot(entities=hostile, beliefs=world.beliefs, speaker="jamie")
    plain_text, plain_atoms = ground_atoms(world)
    bad_text, bad_atoms = ground_atoms(bad)
    assert bad_text == plain_text == [load_domain_program()]
    assert bad_atoms == plain_atoms


def test_plan_json_has_the_design_shape() -> None:
    entities, facts = coke_on("fridge", "kitchen")
    data = bring_coke(two_rooms(entities, facts)).to_json()  # type: ignore[attr-defined]
    assert set(data) == {"status", "steps", "assumptions", "stats"}
    assert data["steps"][0] == {"t": 1, "action": "moveIn", "args": ["kitchen", "study", "door1"]}
    assert data["stats"]["time_s"] > 0
