"""A person not where the robot thought: what it forgets, keeps and searches next."""

from __future__ import annotations

from asp.goals import make_goal
from asp.initial_state import build_problem
from asp.run.whereabouts import Missed, lose_person, missed_person
from kb.facts import Fact, Pred
from kb.frames import Action, Frame
from kb.snapshot import Source
from kb.store import KnowledgeBase
from kb.world import parse_world

HOUSE = """\
name: two_rooms
speaker: jamie
house:
  rooms:
    - {id: study, x: [0, 4], y: [0, 4]}
    - {id: lounge, x: [4, 8], y: [0, 4]}
  doors:
    - {id: door_sl, rooms: [study, lounge], at: [4, 2], open: true}
  furniture:
    - {id: desk, type: desk, room: study, at: [1, 1], size: [1, 0.6, 0.7]}
    - {id: sofa, type: sofa, room: lounge, at: [6, 3], size: [1.6, 0.6, 0.45]}
    - {id: lounge_table, type: table, room: lounge, at: [6, 1], size: [1, 0.6, 0.7]}
truth:
  robot: {room: study, near: desk}
  people:
    - {id: jamie, name: Jamie, gender: male, room: study, near: desk}
    - {id: mary, name: Mary, gender: female, room: lounge, near: sofa}
  objects: []
knowledge:
  robot: {room: study, near: desk}
  people:
    - {id: jamie, name: Jamie, gender: male, room: study, near: desk}
    - {id: mary, name: Mary, gender: female}
  objects: []
"""

NEAR_SOFA = Fact(Pred.IS_NEAR, ("mary", "sofa"))
IN_LOUNGE = Fact(Pred.IN_ROOM, ("mary", "lounge"))


def kb_seeing_mary_at_the_sofa() -> KnowledgeBase:
    kb = KnowledgeBase.from_world(parse_world(HOUSE, source="two_rooms.yaml"))
    kb.believe(NEAR_SOFA, 1.0)
    kb.believe(IN_LOUNGE, 1.0)
    return kb


def where_mary(kb: KnowledgeBase) -> set[Fact]:
    snapshot = kb.snapshot()
    facts = snapshot.believed_facts() | snapshot.assumed_facts()
    return {f for f in facts if f.args[0] == "mary" and f.pred in (Pred.IS_NEAR, Pred.IN_ROOM)}


def test_a_failed_look_for_a_person_names_who_and_where() -> None:
    snapshot = kb_seeing_mary_at_the_sofa().snapshot()
    assert missed_person("findPerson", ("mary", "sofa"), snapshot) == Missed("mary", "sofa")
    assert missed_person("moveTo", ("mary", "lounge"), snapshot) == Missed("mary", "lounge")


def test_a_failed_step_about_no_person_misses_nobody() -> None:
    snapshot = kb_seeing_mary_at_the_sofa().snapshot()
    assert missed_person("moveTo", ("sofa", "lounge"), snapshot) is None
    assert missed_person("findObj", ("mary", "sofa"), snapshot) is None


def test_where_she_was_seen_is_forgotten_and_the_place_is_searched() -> None:
    kb = kb_seeing_mary_at_the_sofa()
    dropped = lose_person(kb, Missed("mary", "sofa"), kb.snapshot())
    assert set(dropped) == {NEAR_SOFA, IN_LOUNGE}
    assert where_mary(kb) == set()
    assert "sofa" in kb.snapshot().searched


def test_a_sighting_made_during_the_failed_step_is_kept() -> None:
    kb = kb_seeing_mary_at_the_sofa()
    before = kb.snapshot()
    seen_now = Fact(Pred.IS_NEAR, ("mary", "lounge_table"))
    kb.believe(seen_now, 2.0)
    lose_person(kb, Missed("mary", "sofa"), before)
    assert seen_now in where_mary(kb)


def test_a_room_told_of_stays_while_only_a_place_in_it_was_missed() -> None:
    kb = KnowledgeBase.from_world(parse_world(HOUSE, source="two_rooms.yaml"))
    kb.assume(IN_LOUNGE, Source.TOLD)
    kb.assume(NEAR_SOFA, Source.GUESSED)
    lose_person(kb, Missed("mary", "sofa"), kb.snapshot())
    assert where_mary(kb) == {IN_LOUNGE}


def test_a_room_she_is_not_in_is_forgotten_too() -> None:
    kb = KnowledgeBase.from_world(parse_world(HOUSE, source="two_rooms.yaml"))
    kb.assume(IN_LOUNGE, Source.TOLD)
    lose_person(kb, Missed("mary", "lounge"), kb.snapshot())
    assert where_mary(kb) == set()


def test_the_next_plan_assumes_her_at_a_place_not_yet_searched() -> None:
    kb = kb_seeing_mary_at_the_sofa()
    lose_person(kb, Missed("mary", "sofa"), kb.snapshot())
    snapshot = kb.snapshot()
    goal = make_goal([Frame(Action.MOVE, goal="mary")], snapshot)
    guesses = [a.fact for a in build_problem(goal, snapshot).new_assumptions]
    assert guesses and all(f.pred is Pred.IS_NEAR and f.args[1] != "sofa" for f in guesses)


def test_a_failed_hand_over_misses_her_where_she_was_believed() -> None:
    snapshot = kb_seeing_mary_at_the_sofa().snapshot()
    assert missed_person("give", ("book1", "mary", "hand"), snapshot) == Missed("mary", "sofa")


def test_the_robot_no_longer_takes_itself_to_be_next_to_her() -> None:
    kb = kb_seeing_mary_at_the_sofa()
    beside = Fact(Pred.IS_NEAR, ("robot", "mary"))
    kb.believe(beside, 1.0)
    lose_person(kb, Missed("mary", "sofa"), kb.snapshot())
    assert beside not in kb.snapshot().believed_facts()
