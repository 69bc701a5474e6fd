"""A thing seen in a person's hands is one the KB believes they hold, though a hand hides
part of it and one quality is seen otherwise; that quality is not overwritten."""

from __future__ import annotations

from exec_worlds import kb_of, world

from kb.facts import Fact
from kb.observations import fold
from kb.robot import Detection, Observation
from kb.store import KnowledgeBase

TWO_BOOKS = ("    - {id: book1, type: book, on: cupboard, colour: blue, size: medium}\n"
             "    - {id: book2, type: book, on: cupboard, colour: red, size: big}")


def _in_jamies_hands(colour: str, size: str) -> Observation:
    """Both books in Jamie's hands: the blue one seen right, the other as given."""
    blue = Detection("book", "book", "study", held_by="jamie", colour="blue", size="medium")
    seen = Detection("book", "book", "study", held_by="jamie", colour=colour, size=size)
    return Observation(5.0, "study", None, (), (blue, seen), ())


def _handed_both() -> KnowledgeBase:
    kb = kb_of(world(known=TWO_BOOKS))
    for book in ("book1", "book2"):
        kb.retract(Fact.of("isPlaced", book, "cupboard"), 1.0)
        kb.believe(Fact.of("isHeld", book, "jamie"), 1.0)
    return kb


def test_a_held_thing_seen_with_one_quality_otherwise_is_the_one_held() -> None:
    kb = _handed_both()
    folded = fold(kb, [_in_jamies_hands(colour="blue", size="big")])  # book2, bluish
    assert folded.new == () and set(folded.seen) == {"book1", "book2"}


def test_the_quality_seen_otherwise_is_not_kept() -> None:
    kb = _handed_both()
    fold(kb, [_in_jamies_hands(colour="blue", size="big")])
    assert not kb.holds(Fact.of("colour", "book2", "blue"))
