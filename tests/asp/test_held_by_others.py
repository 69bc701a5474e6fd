"""What someone holds is said, not searched for: "the coke" Mary has is hers (issue 14)."""

from __future__ import annotations

from dataclasses import replace
from types import MappingProxyType

from asp_worlds import coke_on, fact, two_rooms

from asp.goals import make_goal
from asp.held_by_others import HeldNotice, held_by_others
from kb.frames import SPEAKER, Action, Attr, Frame, Modifier
from kb.snapshot import KnowledgeSnapshot

MARY = [("mary", "female", "Mary")]
MARY_HAS_COKE1 = [fact("isHeld", "coke1", "mary"), fact("graspable", "coke1")]


def world(*, a_free_coke: bool = False) -> KnowledgeSnapshot:
    entities: list[tuple[str, str] | tuple[str, str, str]] = [*MARY, ("coke1", "coke")]
    beliefs = list(MARY_HAS_COKE1)
    if a_free_coke:
        more, facts = coke_on("kitchen_table", "kitchen", "coke2")
        entities += more
        beliefs += facts
    return two_rooms(entities, beliefs)


def bring(determiner: str | None, goal: str = SPEAKER, action: Action = Action.BRING) -> Frame:
    modifiers = () if determiner is None else (Modifier(Attr.DETERMINER, "coke", determiner),)
    return Frame(action, object="coke", goal=goal, modifiers=modifiers)


def notice(frame: Frame, snapshot: KnowledgeSnapshot) -> HeldNotice:
    return held_by_others(make_goal([frame], snapshot), snapshot, [frame])


def test_the_coke_mary_holds_is_refused_with_who_has_it() -> None:
    refusal = notice(bring("definite"), world()).refusal
    assert refusal.startswith("Mary has the coke, and I can't take things out of people's hands")
    assert "coke1" not in refusal


def test_it_with_no_determiner_is_that_very_coke() -> None:
    assert notice(bring(None, action=Action.GIVE), world()).refusal.startswith("Mary has")


def test_a_coke_when_mary_has_the_only_one_known_is_answered_not_searched_for() -> None:
    assert notice(bring("indefinite"), world()).refusal == (
        "Mary has the only coke I know of, and I can't take things out of people's hands."
        ' If there is another, ask me again and say where to look, as in "a coke from the'
        ' kitchen".'
    )


def from_the_kitchen() -> Frame:
    return replace(bring("indefinite"), source="kitchen")


def test_a_coke_from_a_place_said_is_looked_for_and_the_robot_says_whose_it_knows() -> None:
    held = notice(from_the_kitchen(), world())
    assert held.refusal == ""
    assert held.looking({"coke": "kitchen_table"}) == (
        "The coke I know of is with Mary; I'll look for another on the kitchen table first."
    )


def test_a_coke_is_looked_for_when_the_robot_was_told_of_one_it_has_not_seen() -> None:
    snapshot = two_rooms(
        [*MARY, ("coke1", "coke"), ("coke2", "coke")],
        MARY_HAS_COKE1,
        assumptions=[fact("isPlaced", "coke2", "fridge")],
    )
    told = replace(snapshot.entities["coke2"], assumed=True)
    snapshot = replace(snapshot, entities=MappingProxyType({**snapshot.entities, "coke2": told}))
    assert notice(bring("indefinite"), snapshot).refusal == ""


def test_a_search_for_another_coke_that_ran_out_says_whose_it_knows() -> None:
    assert notice(from_the_kitchen(), world()).report() == "The coke I know of is with Mary."


def test_two_cokes_is_a_count_not_a_reference() -> None:
    frame = Frame(
        Action.BRING, object="coke", goal=SPEAKER, modifiers=(Modifier(Attr.NUMBER, "coke", 2),)
    )
    assert notice(frame, world()).refusal == ""


def test_a_free_coke_known_elsewhere_needs_no_words() -> None:
    assert notice(bring("definite"), world(a_free_coke=True)).items == ()


def test_what_the_receiver_holds_already_is_not_someone_elses() -> None:
    assert notice(bring("definite", goal="mary"), world()).items == ()


def test_where_is_the_coke_is_answered_with_who_has_it() -> None:
    frame = Frame(
        Action.FIND, object="coke", modifiers=(Modifier(Attr.DETERMINER, "coke", "definite"),)
    )
    assert notice(frame, world()).refusal == "Mary has the coke."


def test_what_the_speaker_holds_is_said_as_you_have_it() -> None:
    snapshot = two_rooms([("coke1", "coke")], [fact("isHeld", "coke1", "jamie")])
    refusal = notice(bring("definite", goal="robot", action=Action.GET), snapshot).refusal
    assert refusal.startswith("You have the coke")
