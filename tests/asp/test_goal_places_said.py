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
