"""The executive names a thing by what tells it apart from others of its kind."""

from __future__ import annotations

from exec_worlds import kb_of, world

from asp.run.report import Labels
from kb.facts import Fact, Pred

TWO_CUPS = (
    "    - {id: cup1, type: cup, colour: red, on: kitchen_table}\n"
    "    - {id: cup2, type: cup, colour: blue, on: cupboard}\n"
)
ONE_RED_COKE = "    - {id: coke1, type: coke, colour: red, on: cupboard}\n"


def test_two_cups_are_told_apart_by_their_colour() -> None:
    with kb_of(world(known=TWO_CUPS)) as kb:
        label = Labels(kb.snapshot())
    assert (label("cup1"), label("cup2")) == ("the red cup", "the blue cup")


def test_the_only_coke_is_the_coke_whatever_its_colour() -> None:
    with kb_of(world(known=ONE_RED_COKE)) as kb:
        assert Labels(kb.snapshot())("coke1") == "the coke"


def test_a_thing_only_assumed_is_named_by_what_was_asked_for() -> None:
    with kb_of(world(known=TWO_CUPS)) as kb:
        thing = kb.add_entity("cup", id_hint="cup", assumed=True).id
        kb.believe(Fact.of("colour", thing, "green"), kb.now)
        assert Labels(kb.snapshot())(thing) == "the green cup"


def test_a_thing_forgotten_since_is_named_by_what_was_asked_of_it() -> None:
    with kb_of(world(known=TWO_CUPS)) as kb:
        label = Labels(kb.snapshot(), {"cup_9": {Pred.COLOUR: "red"}})
    assert label("cup_9") == "the red cup"


def test_three_apples_are_told_apart_by_what_only_each_has() -> None:
    apples = (
        "    - {id: apple1, type: apple, colour: red, size: small, on: cupboard}\n"
        "    - {id: apple2, type: apple, colour: red, size: medium, on: cupboard}\n"
        "    - {id: apple3, type: apple, colour: green, size: small, on: cupboard}\n"
    )
    with kb_of(world(known=apples)) as kb:
        label = Labels(kb.snapshot())
    assert [label(a) for a in ("apple1", "apple2", "apple3")] == [
        "the small red apple", "the medium apple", "the green apple"
    ]


def test_an_orange_is_never_the_orange_orange() -> None:
    oranges = (
        "    - {id: orange1, type: orange, colour: orange, on: cupboard}\n"
        "    - {id: orange2, type: orange, colour: orange, size: medium, on: cupboard}\n"
    )
    with kb_of(world(known=oranges)) as kb:
        label = Labels(kb.snapshot())
    assert (label("orange1"), label("orange2")) == ("the orange", "the medium orange")
