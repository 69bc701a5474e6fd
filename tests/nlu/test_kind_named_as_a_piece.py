"""A kind of furniture whose word is also one piece's name ("bed" of the bed and the
guest bed): said with an article it is the kind, and the robot asks which."""

from __future__ import annotations

import pytest

from asp.goals import GoalError, make_goal
from chatbot.nlu.understand import Understander
from kb.lexicon import Lexicon
from kb.snapshot import Entity
from kb.store import KnowledgeBase
from kb.types import TypeHierarchy
from kb.world import load_world


def _lexicon() -> Lexicon:
    types = TypeHierarchy()
    beds = (Entity("bedroom", "room"), Entity("bed", "bed"), Entity("guest_bed", "bed"),
            Entity("fridge", "fridge"))
    return Lexicon.build(types, beds, rooms={"bed": "bedroom"})


def test_the_word_of_a_kind_with_several_pieces_is_the_kind() -> None:
    sense = _lexicon().sense("bed")
    assert sense is not None and not sense.is_entity


def test_the_piece_is_named_with_its_room() -> None:
    sense = _lexicon().sense("bedroom bed")
    assert sense is not None and sense.is_entity and sense.name == "bed"


def test_a_kind_with_one_piece_names_the_piece() -> None:
    sense = _lexicon().sense("fridge")
    assert sense is not None and sense.is_entity


def test_the_bed_asks_which_bed(understander: Understander) -> None:
    frames = understander.understand("put the cup on the bed").frames
    with KnowledgeBase.from_world(load_world(None)) as kb, pytest.raises(
        GoalError, match="which bed"
    ):
        make_goal(frames, kb.snapshot())


def test_the_bed_in_the_bedroom_is_that_bed(understander: Understander) -> None:
    frames = understander.understand("put the cup on the bed in the bedroom").frames
    with KnowledgeBase.from_world(load_world(None)) as kb:
        goal = make_goal(frames, kb.snapshot())
    assert [c.target for c in goal.conditions] == ["bed"]


def test_looking_for_someone_at_the_bed_asks_nothing(understander: Understander) -> None:
    frames = understander.understand("Look for Alex at the bed.").frames
    with KnowledgeBase.from_world(load_world(None)) as kb:
        goal = make_goal(frames, kb.snapshot())
    assert [c.subject for c in goal.conditions] == ["alex"]
