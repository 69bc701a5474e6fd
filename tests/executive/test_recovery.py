"""After a failed step: retry a slipped grasp, search for a moved person, go round a door."""

from __future__ import annotations

from test_whereabouts import kb_seeing_mary_at_the_sofa

from asp.run.recovery import MAX_ATTEMPTS, Next, recover
from kb.robot import SkillOutcome, SkillStatus, Step


def decide(action: str, args: tuple[str, ...], attempt: int = 1, **kw: object) -> Next:
    outcome = SkillOutcome(Step(action, args), SkillStatus.FAILED, "it did not work")
    options: dict[str, object] = {"fits": True, "looked_for": {}}
    options.update(kw)
    return recover(
        action,
        args,
        outcome,
        attempt,
        before=kb_seeing_mary_at_the_sofa().snapshot(),
        label=str,
        **options,  # type: ignore[arg-type]
    ).next


def test_a_slipped_grasp_is_tried_again_while_it_still_fits() -> None:
    assert decide("pickup", ("cup1", "sofa", "hand")) is Next.RETRY


def test_a_grasp_that_no_longer_fits_means_a_new_plan() -> None:
    assert decide("pickup", ("cup1", "sofa", "hand"), fits=False) is Next.REPLAN


def test_a_step_that_failed_too_often_ends_the_task() -> None:
    assert decide("pickup", ("cup1", "sofa", "hand"), MAX_ATTEMPTS) is Next.GIVE_UP


def test_a_person_missed_at_a_place_is_searched_for() -> None:
    assert decide("findPerson", ("mary", "sofa")) is Next.SEARCH_PERSON


def test_a_person_missed_twice_at_one_place_is_no_new_search() -> None:
    looked = {"mary": ["lounge"]}
    assert decide("moveTo", ("mary", "lounge"), MAX_ATTEMPTS, looked_for=looked) is Next.GIVE_UP


def test_a_door_the_robot_could_not_pass_is_gone_round() -> None:
    assert decide("moveIn", ("lounge", "study", "door_sl")) is Next.GO_ROUND


def test_going_round_a_door_names_it_and_does_not_repeat_the_failure() -> None:
    args = ("lounge", "study", "door_sl")
    outcome = SkillOutcome(Step("moveIn", args), SkillStatus.FAILED, "the door is blocked")
    recovery = recover(
        "moveIn",
        args,
        outcome,
        1,
        fits=True,
        looked_for={},
        before=kb_seeing_mary_at_the_sofa().snapshot(),
        label=lambda thing: f"the {thing}",
    )
    assert recovery.reason == "I can't get through the door_sl, so I'm going another way"


def test_a_look_that_found_nothing_is_a_search_going_on() -> None:
    args = ("remote_1", "sofa")
    outcome = SkillOutcome(Step("findObj", args), SkillStatus.FAILED, "no remote on the sofa")
    recovery = recover(
        "findObj",
        args,
        outcome,
        1,
        fits=True,
        looked_for={},
        before=kb_seeing_mary_at_the_sofa().snapshot(),
        label=lambda thing: f"the {thing}",
    )
    assert recovery.searching and recovery.reason == "the remote_1 is not on the sofa"
