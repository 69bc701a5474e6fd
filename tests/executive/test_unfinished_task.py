"""A task cut off before its end (the process killed) leaves nothing for the next one."""

from __future__ import annotations

import pytest
from exec_worlds import HOUSE
from exec_worlds import world as row_world

from asp.result import PlanStep
from asp.run.bookkeeping import drop_unfinished, record_step, start_task
from kb.facts import Fact, Pred
from kb.robot import Detection, Observation, SkillOutcome, SkillStatus, Step
from kb.snapshot import Source
from kb.store import KnowledgeBase, KnowledgeBaseError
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


def test_a_fault_while_recording_a_steps_effects_keeps_none_of_its_observations(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    kb = KnowledgeBase.from_world(row_world(COKE))
    before = (kb.beliefs(), kb.history(1000))
    go = PlanStep(
        1,
        "moveTo",
        ("cupboard", "kitchen"),
        frozenset(),
        frozenset(),
        frozenset({f("isNear", "robot", "cupboard")}),
        frozenset({f("isNear", "robot", "desk")}),
        frozenset(),
    )
    seen = Observation(
        4.0, "kitchen", "cupboard", (), (Detection("coke", "coke", "kitchen", on="cupboard"),)
    )

    def broken(self: KnowledgeBase, fact: Fact, time: float | None = None) -> bool:
        raise KnowledgeBaseError("the disk is full")

    monkeypatch.setattr(KnowledgeBase, "retract", broken)  # the step's delete effect fails
    outcome = SkillOutcome(Step("moveTo", go.args), SkillStatus.SUCCEEDED, observations=(seen,))
    with pytest.raises(KnowledgeBaseError):
        record_step(kb, go, outcome, (seen,), kb.snapshot())
    assert (kb.beliefs(), kb.history(1000)) == before
