"""A door found blocked is remembered across tasks, and forgotten once passed."""

from __future__ import annotations

from exec_fake_robot import FakeRobot
from exec_worlds import SIDE_DOOR, kb_of, world

from asp.planner import Planner
from asp.run.executive import Executive
from kb.facts import Fact, Pred
from kb.frames import Action, Frame

BRING_COKE = [Frame(Action.BRING, object="coke", source="kitchen", goal="speaker")]
COKES = (
    "    - {id: coke1, type: coke, on: kitchen_table}\n"
    "    - {id: coke2, type: coke, on: kitchen_table}"
)


def first_door(robot: FakeRobot) -> str:
    return next(s.args[2] for s in robot.executed if s.action == "moveIn")


def test_a_blocked_door_is_a_belief_the_next_task_plans_round() -> None:
    spec = world(truth=COKES, doors=SIDE_DOOR)
    kb, planner = kb_of(spec), Planner()
    probe = FakeRobot(spec)
    Executive(kb_of(spec), probe, planner).run(BRING_COKE)
    taken = first_door(probe)
    robot = FakeRobot(spec, blocked={taken})
    assert Executive(kb, robot, planner).run(BRING_COKE).ok
    assert kb.holds(Fact(Pred.BLOCKED, (taken,)))
    robot.blocked.clear()
    robot.executed.clear()
    assert Executive(kb, robot, planner).run(BRING_COKE).ok
    assert first_door(robot) != taken


def test_with_no_other_way_a_remembered_door_is_tried_and_forgotten_once_passed() -> None:
    spec = world(truth="    - {id: coke1, type: coke, on: kitchen_table}")
    kb, robot = kb_of(spec), FakeRobot(spec)
    door = next(d.id for d in spec.doors if "kitchen" in d.rooms and "study" in d.rooms)
    kb.believe(Fact(Pred.BLOCKED, (door,)), 1.0)
    assert Executive(kb, robot, Planner()).run(BRING_COKE).ok
    assert not kb.holds(Fact(Pred.BLOCKED, (door,)))


def test_a_search_going_on_is_said_once_a_place_with_where_next() -> None:
    from asp.run import events as ev

    spec = world(truth="    - {id: coke1, type: coke, on: cupboard}")
    events: list[ev.ExecutiveEvent] = []
    robot = FakeRobot(spec)
    Executive(kb_of(spec), robot, Planner(), [events.append]).run(
        [Frame(Action.BRING, object="coke", goal="speaker")]
    )
    searching = [e for e in events if isinstance(e, ev.Replanned) and e.searching]
    assert searching and all(" not on " in e.reason for e in searching)
    assert not [e for e in events if isinstance(e, ev.Conflict) and e.reason]


def test_the_places_a_task_searched_are_free_for_the_next_request() -> None:
    spec = world()
    kb = kb_of(spec)
    outcome = Executive(kb, FakeRobot(spec), Planner()).run(BRING_COKE)
    assert not outcome.ok and outcome.searched
    assert not kb.searched()


BRING_DINING_COKE = [Frame(Action.BRING, object="coke", source="dining_room", goal="speaker")]
DINING_COKE = "    - {id: coke1, type: coke, on: dining_table}"


def test_a_room_whose_every_door_is_blocked_is_said_so_back_with_the_speaker() -> None:
    spec = world(truth=DINING_COKE, known=DINING_COKE)
    robot = FakeRobot(spec, blocked={"door_kd"})
    outcome = Executive(kb_of(spec), robot, Planner()).run(BRING_DINING_COKE)
    assert outcome.reason.startswith(
        "I could not get into the dining room to bring a coke to Jamie: every door into it"
        " is blocked"
    )
    assert robot.executed[-1].action == "moveTo" and robot.executed[-1].args[0] == "jamie"


def test_the_way_back_goes_round_a_door_found_blocked() -> None:
    spec = world(truth=DINING_COKE, known=DINING_COKE, doors=SIDE_DOOR)
    probe = FakeRobot(spec)
    Executive(kb_of(spec), probe, Planner()).run(BRING_DINING_COKE)
    taken = first_door(probe)
    robot = FakeRobot(spec, blocked={taken, "door_kd"})
    Executive(kb_of(spec), robot, Planner()).run(BRING_DINING_COKE)
    through = [s.args[2] for s in robot.executed if s.action == "moveIn"]
    assert through.count(taken) == 1 and through[-1] != taken
