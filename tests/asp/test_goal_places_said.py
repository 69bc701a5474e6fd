"""Where a command says a thing is, and where the robot went just before, in the goal."""

from __future__ import annotations

from asp.goal_json import goal_to_json
from asp.goals import make_goal
from kb.frames import Action, Attr, Frame, Modifier
from kb.snapshot import KnowledgeSnapshot
from kb.store import KnowledgeBase
from kb.world import load_world


def _house() -> KnowledgeSnapshot:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        return kb.snapshot()


def test_the_book_on_the_desk_is_the_one_known_book_there() -> None:
    the = Modifier(Attr.DETERMINER, "book", "definite")
    goal = make_goal([Frame(Action.BRING, object="book", source="desk", modifiers=(the,))],
                     _house())
    assert goal_to_json(goal)["conditions"][0]["thing"]["entity"] == "marys_book"


def test_a_find_after_a_move_looks_in_that_room_first() -> None:
    goal = make_goal([Frame(Action.MOVE, goal="dining_room"), Frame(Action.FIND, object="bowl")],
                     _house())
    assert goal.assumptions and set(goal.assumptions[0].places) <= {"dining_table"}


def test_all_the_books_are_every_book_the_robot_knows() -> None:
    every = Modifier(Attr.DETERMINER, "book", "all")
    goal = make_goal([Frame(Action.PUT, object="book", goal="desk", modifiers=(every,))],
                     _house())
    assert goal_to_json(goal)["conditions"][0]["thing"]["count"] == 3


def test_a_count_said_with_all_is_the_count() -> None:
    mods = (Modifier(Attr.DETERMINER, "book", "all"), Modifier(Attr.NUMBER, "book", 2))
    goal = make_goal([Frame(Action.PUT, object="book", goal="desk", modifiers=mods)], _house())
    assert goal_to_json(goal)["conditions"][0]["thing"]["count"] == 2
