"""A fragment rewrites the last task's frames: added, replaced, swapped."""

from __future__ import annotations

import pytest

from chatbot.dialogue_acts.edits import edited
from chatbot.dialogue_acts.fragments import Fragment, Mode, Part, Said
from kb.frames import SPEAKER, Action, Attr, Frame, Modifier
from kb.snapshot import KnowledgeSnapshot
from kb.store import KnowledgeBase
from kb.world import load_world

GIVE_MARY_A_COKE = Frame(Action.GIVE, object="coke", goal="mary",
                         modifiers=(Modifier(Attr.DETERMINER, "coke", "indefinite"),))
BRING_ME_TWO_APPLES = Frame(Action.BRING, object="apple", goal=SPEAKER,
                            modifiers=(Modifier(Attr.NUMBER, "apple", 2),))


@pytest.fixture(scope="module")
def snapshot() -> KnowledgeSnapshot:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        return kb.snapshot()


def _count(frame: Frame) -> int:
    return next((int(m.value) for m in frame.modifiers if m.attr is Attr.NUMBER), 1)


def test_a_person_added_gets_the_same_thing(snapshot: KnowledgeSnapshot) -> None:
    fragment = Fragment(Mode.ADD, (Said(Part.PERSON, "alex"),))
    out = edited(fragment, (GIVE_MARY_A_COKE,), snapshot)
    alex = Frame(Action.GIVE, object="coke", goal="alex", modifiers=GIVE_MARY_A_COKE.modifiers)
    assert out == (GIVE_MARY_A_COKE, alex)


def test_a_person_taken_back_is_replaced_everywhere(snapshot: KnowledgeSnapshot) -> None:
    fragment = Fragment(Mode.REPLACE, (Said(Part.PERSON, "mary", negated=True),
                                       Said(Part.PERSON, SPEAKER)))
    out = edited(fragment, (GIVE_MARY_A_COKE,), snapshot)
    assert out is not None and out[0].goal == SPEAKER and out[0].object == "coke"


def test_a_number_replaces_the_count(snapshot: KnowledgeSnapshot) -> None:
    out = edited(Fragment(Mode.REPLACE, (Said(Part.NUMBER, number=3),)),
                 (BRING_ME_TWO_APPLES,), snapshot)
    assert out is not None and _count(out[0]) == 3


def test_one_not_two_leaves_one(snapshot: KnowledgeSnapshot) -> None:
    fragment = Fragment(Mode.REPLACE, (Said(Part.NUMBER, number=1),
                                       Said(Part.NUMBER, number=2, negated=True)))
    out = edited(fragment, (BRING_ME_TWO_APPLES,), snapshot)
    assert out is not None and _count(out[0]) == 1


def test_a_colour_replaces_the_colour(snapshot: KnowledgeSnapshot) -> None:
    blue_book = Frame(Action.BRING, object="book", goal="alex",
                      modifiers=(Modifier(Attr.COLOUR, "book", "blue"),))
    fragment = Fragment(Mode.REPLACE, (Said(Part.QUALITY, colour="blue", negated=True),
                                       Said(Part.QUALITY, colour="red")))
    out = edited(fragment, (blue_book,), snapshot)
    assert out is not None
    assert [(m.attr, m.value) for m in out[0].modifiers] == [(Attr.COLOUR, "red")]


def test_a_thing_added_keeps_the_recipient_unless_one_is_said(snapshot: KnowledgeSnapshot) -> None:
    fragment = Fragment(Mode.ADD, (Said(Part.THING, "orange", number=2),
                                   Said(Part.PERSON, "mary")))
    out = edited(fragment, (BRING_ME_TWO_APPLES,), snapshot)
    assert out is not None and len(out) == 2
    assert (out[1].object, out[1].goal, _count(out[1])) == ("orange", "mary", 2)


def test_a_place_said_again_replaces_the_place_said_before(snapshot: KnowledgeSnapshot) -> None:
    put = Frame(Action.PUT, object="remote", goal="living_table")
    out = edited(Fragment(Mode.REPLACE, (Said(Part.PLACE, "dining_table"),)), (put,), snapshot)
    assert out is not None and out[0].goal == "dining_table" and out[0].action is Action.PUT


def test_the_other_way_round_swaps_the_things(snapshot: KnowledgeSnapshot) -> None:
    frames = (Frame(Action.GIVE, object="apple", goal="james"),
              Frame(Action.GIVE, object="orange", goal="alex"))
    out = edited(Fragment(Mode.SWAP, ()), frames, snapshot)
    assert out is not None and [(f.goal, f.object) for f in out] == [
        ("james", "orange"), ("alex", "apple")
    ]


def test_a_number_for_a_task_with_no_thing_fits_nothing(snapshot: KnowledgeSnapshot) -> None:
    move = Frame(Action.MOVE, goal="kitchen")
    assert edited(Fragment(Mode.REPLACE, (Said(Part.NUMBER, number=2),)), (move,), snapshot) is None


def test_a_kind_of_the_thing_asked_for_narrows_it(snapshot: KnowledgeSnapshot) -> None:
    drink = Frame(Action.BRING, object="drink", goal=SPEAKER)
    out = edited(Fragment(Mode.REFINE, (Said(Part.THING, "pepsi", definite=False),)),
                 (drink,), snapshot)
    assert out is not None and out[0].object == "pepsi"


def test_a_thing_that_is_no_kind_of_the_one_asked_for_narrows_nothing(
    snapshot: KnowledgeSnapshot,
) -> None:
    coke = Frame(Action.BRING, object="coke", goal=SPEAKER)
    assert edited(Fragment(Mode.REFINE, (Said(Part.THING, "pepsi"),)), (coke,), snapshot) is None


def test_a_thing_first_moves_its_task_to_the_front(snapshot: KnowledgeSnapshot) -> None:
    frames = (Frame(Action.BRING, object="water", goal=SPEAKER),
              Frame(Action.BRING, object="coke", goal=SPEAKER))
    out = edited(Fragment(Mode.FIRST, (Said(Part.THING, "coke"),)), frames, snapshot)
    assert out is not None and [f.object for f in out] == ["coke", "water"]


def test_first_about_what_no_task_holds_changes_nothing(snapshot: KnowledgeSnapshot) -> None:
    frames = (Frame(Action.BRING, object="water", goal=SPEAKER),
              Frame(Action.BRING, object="coke", goal=SPEAKER))
    assert edited(Fragment(Mode.FIRST, (Said(Part.THING, "beer"),)), frames, snapshot) is None
