"""What the executive says: steps, goals, assumptions, explanations, failure reports."""

from __future__ import annotations

from exec_worlds import kb_of, world

from asp.actions import Assumed
from asp.goals import Condition, Goal, Wanted
from asp.run.briefing import not_so
from asp.run.report import (
    Labels,
    assumption_text,
    explain_step,
    goal_text,
    met_text,
    nothing_found_text,
    step_text,
)
from kb.facts import Fact, Pred

LABELS = Labels(kb_of(world(known="    - {id: coke1, type: coke, on: cupboard}")).snapshot())


def test_a_step_reads_as_a_person_would_say_it() -> None:
    assert (
        step_text("pickup", ("coke1", "cupboard", "hand"), LABELS)
        == "pick up the coke from the cupboard"
    )


def test_a_move_into_a_room_names_the_room() -> None:
    assert step_text("moveIn", ("kitchen", "study", "door_sk"), LABELS) == "go into the kitchen"


def test_a_door_to_open_is_named_by_its_rooms_not_its_id() -> None:
    assert (
        step_text("openDoor", ("door_sk", "study"), LABELS)
        == "open the door between the study and the kitchen"
    )


def test_a_goal_to_bring_reads_with_the_person() -> None:
    goal = Goal((Wanted("coke", "coke"),), (Condition(Pred.IS_HELD, "coke", "jamie"),))
    assert goal_text(goal, LABELS) == "bring a coke to Jamie"


def test_an_assumption_reads_as_a_sentence() -> None:
    atom = Assumed(Fact.of("isPlaced", "coke1", "cupboard"))
    assert assumption_text(atom, LABELS) == "the coke is on the cupboard"


def test_the_explanation_names_step_goal_and_assumptions() -> None:
    text = explain_step(
        "go to the cupboard", (2, 7), "bring a coke to Jamie", ["the coke is on the cupboard"]
    )
    assert text == (
        "I am about to go to the cupboard (step 2 of 7) to bring a coke to Jamie."
        " I am assuming that the coke is on the cupboard."
    )


def test_a_goal_without_a_step_is_a_plan_being_made() -> None:
    text = explain_step(None, (0, 0), "bring a coke to Jamie", [])
    assert text == "I am working out a plan to bring a coke to Jamie."


def test_a_failed_search_names_the_room_and_the_places() -> None:
    text = nothing_found_text("coke", "kitchen", ["kitchen_table", "cupboard"], LABELS)
    assert text == "there was no coke in the kitchen: I searched the kitchen table and the cupboard"


def test_a_search_that_left_the_room_says_so() -> None:
    rooms = {"kitchen_table": "kitchen", "dining_table": "dining_room"}
    text = nothing_found_text(
        "coke", "kitchen", ["kitchen_table", "dining_table"], LABELS, rooms.get
    )
    assert text.startswith("there was no coke in the kitchen, nor anywhere else I looked")


def test_a_forgotten_similar_object_is_still_named_by_its_kind() -> None:
    assert LABELS("coke_7") == "the coke"


def test_a_thing_known_by_its_label_and_owner_reads_as_the_owners() -> None:
    known = "    - {id: jamies_book, type: book, on: desk, owner: jamie, label: jamies_book}"
    labels = Labels(kb_of(world(known=known)).snapshot())
    assert (
        step_text("pickup", ("jamies_book", "desk", "hand"), labels)
        == "pick up Jamie's book from the desk"
    )


def test_someone_already_found_is_said_with_where_they_are() -> None:
    condition = Condition(Pred.IS_NEAR, "jamie", None)
    said = met_text(condition, ("jamie",), LABELS)
    assert said == "I know where Jamie is (near the desk in the study)"


def test_a_thing_guessed_at_one_place_and_seen_at_another_is_said_where_it_is() -> None:
    from asp.run.briefing import miss_text

    with kb_of(world(known="    - {id: coke1, type: coke, on: cupboard}")) as kb:
        label = Labels(kb.snapshot())
    guess = Assumed(Fact.of("isPlaced", "coke1", "kitchen_table"))
    assert miss_text(guess, label) == "the coke is on the cupboard, not on the kitchen table"


def test_a_kind_named_in_the_plural_takes_a_plural_verb() -> None:
    assert nothing_found_text("chips", None, (), LABELS) == "there were no chips where I looked"
    assert not_so(Assumed(Fact.of("isPlaced", "chips_1", "cupboard")), LABELS) == (
        "the chips are not on the cupboard"
    )


def test_a_name_ending_in_s_is_no_plural() -> None:
    from asp.run.report import plural

    assert not plural("James") and plural("the chips") and not plural("the glass")


def test_a_guess_seen_true_since_is_no_longer_said_as_an_assumption() -> None:
    from asp.result import PlanStep
    from asp.run.task import Task

    with kb_of(world(known="    - {id: coke1, type: coke, on: cupboard}")) as kb:
        snapshot = kb.snapshot()
    seen = Assumed(Fact.of("isPlaced", "coke1", "cupboard"))
    guess = Assumed(Fact.of("isPlaced", "coke1", "kitchen_table"))
    look = PlanStep(1, "findObj", ("coke1", "cupboard"), frozenset({seen, guess}),
                    frozenset(), frozenset(), frozenset(), frozenset())
    goal = Goal((Wanted("coke", "coke"),), (Condition(Pred.IS_HELD, "coke", "jamie"),))
    task = Task(goal, 0.0, snapshot, plan=[look])
    assert task.premises(snapshot, Labels(snapshot)) == ("the coke is on the kitchen table",)
