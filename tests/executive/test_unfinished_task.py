"""A task cut off before its end (the process killed) leaves nothing for the next one."""

from __future__ import annotations

from exec_worlds import HOUSE
from exec_worlds import world as row_world

from asp.bookkeeping import drop_unfinished, start_task
from kb.facts import Fact, Pred
from kb.snapshot import Source
from kb.store import KnowledgeBase
from kb.world import parse_world

COKE = "    - {id: coke1, type: coke, on: cupboard, colour: red, size: small}"


def f(pred: str, *args: str) -> Fact:
    return Fact(Pred(pred), args)


def killed_after_adopting() -> tuple[KnowledgeBase, str]:
    """Return a KB as a task leaves it when killed after adopting its plan."""
    kb = KnowledgeBase.from_world(row_world(COKE))
    guess = kb.add_entity("coke", id_hint="coke", assumed=True, time=1.0)
    kb.assume(f("isPlaced", guess.id, "kitchen_table"), Source.GUESSED, 1.0)
    kb.assume(f("isNear", "jamie", "kitchen_table"), Source.GOAL, 1.0)
    return kb, guess.id


def test_a_killed_tasks_guesses_are_dropped_when_the_next_task_starts() -> None:
    kb, guess = killed_after_adopting()
    start_task(kb, age=False)
    assert kb.assumptions() == ()
    assert kb.entity(guess) is None


def test_what_a_person_told_survives_the_start_of_a_task() -> None:
    kb, _ = killed_after_adopting()
    told = kb.add_entity("cup", id_hint="cup", assumed=True, time=2.0)
    kb.assume(f("isPlaced", told.id, "desk"), Source.TOLD, 2.0)
    drop_unfinished(kb)
    assert [a.fact for a in kb.assumptions()] == [f("isPlaced", told.id, "desk")]
    assert kb.entity(told.id) is not None


def test_a_world_files_own_guess_is_not_taken_for_a_leftover() -> None:
    text = HOUSE.replace("TRUTH", COKE).replace("DOORS", "")
    guessed = "    []\n  assumptions:\n    - {fact: [isNear, jamie, dining_table], source: guessed}"
    text = text.replace("KNOWN", guessed)
    kb = KnowledgeBase.from_world(parse_world(text, source="row.yaml"))
    assert drop_unfinished(kb) == ()
    assert kb.is_assumed(f("isNear", "jamie", "dining_table"))
