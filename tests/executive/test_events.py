"""Executive events and outcomes: invariants and their JSON."""

from __future__ import annotations

import json

import pytest

from asp.actions import Assumed
from asp.run import events as ev
from kb.facts import Fact

STEP = ev.StepRef(
    2, "findObj", ("coke_1", "kitchen_table"), "look for the coke on the kitchen table"
)


def test_a_step_ref_has_no_negative_index() -> None:
    with pytest.raises(ValueError):
        ev.StepRef(-1, "moveTo", ("desk", "study"))


def test_an_outcome_needs_a_reason() -> None:
    with pytest.raises(ValueError):
        ev.Outcome(ev.OutcomeStatus.FAILED, "")


def test_an_outcome_counts_are_not_negative() -> None:
    with pytest.raises(ValueError):
        ev.Outcome(ev.OutcomeStatus.REACHED, "done", steps_taken=-1)


def test_a_conflict_names_its_facts_and_whether_it_is_on_a_later_step() -> None:
    fact = Fact.of("isPlaced", "coke_1", "kitchen_table")
    data = ev.Conflict(STEP, (Assumed(fact),), True, reason="gone").to_json()
    assert data["event"] == "conflict" and data["later"] is True
    assert data["facts"] == ["assume(isPlaced(coke_1,kitchen_table))"]


def test_every_kind_of_event_is_plain_json() -> None:
    fact = Fact.of("isPlaced", "coke_1", "kitchen_table")
    events: list[ev.ExecutiveEvent] = [
        ev.Planned((STEP,), ("isPlaced(coke_a1,kitchen_table)",), 0.05),
        ev.StepStarted(STEP, 2),
        ev.StepDone(STEP, 1.5),
        ev.StepFailed(STEP, "failed", "slipped"),
        ev.Observed(STEP, ("coke_1",), ("coke_2",), (str(fact),), ("kitchen_table",)),
        ev.Conflict(STEP, (fact,), False),
        ev.Opportunity("beer_2", "beer", "beer_1", True),
        ev.Assumed(Assumed(fact), "kitchen_table", "guessed"),
        ev.Replanned("because", (STEP,), 0.1),
        ev.GoalReached("done"),
        ev.GoalFailed("no coke"),
        ev.Stopped("stopped by the user"),
    ]
    kinds = [json.loads(json.dumps(e.to_json()))["event"] for e in events]
    assert len(set(kinds)) == len(events)


def test_an_outcome_reads_back_its_counts() -> None:
    outcome = ev.Outcome(ev.OutcomeStatus.REACHED, "done", 7, 1, ("kitchen_table",), 4.2)
    assert outcome.to_json()["steps_taken"] == 7 and outcome.ok


def test_limits_refuse_a_time_limit_that_is_not_positive() -> None:
    from asp.run.task import Limits

    with pytest.raises(ValueError):
        Limits(step_timeout_s=0)


def test_a_violation_names_at_least_one_fact() -> None:
    from asp.run.monitor import Violation

    with pytest.raises(ValueError):
        Violation(0, ev.ConflictKind.PRECONDITION, ())
