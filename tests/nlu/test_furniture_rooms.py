"""A kind of furniture said with its room is the house's one piece of it there."""

from __future__ import annotations

from chatbot.nlu.furniture_rooms import with_furniture_named
from kb.lexicon import Lexicon
from kb.snapshot import Entity
from kb.types import TypeHierarchy

HOUSE = Lexicon.build(TypeHierarchy(), (
    Entity("kitchen", "room"), Entity("living_room", "room"), Entity("guest_bedroom", "room"),
    Entity("kitchen_table", "table"), Entity("living_table", "table"),
    Entity("bed", "bed"), Entity("guest_bed", "bed"), Entity("sofa", "sofa"),
))


def test_the_table_in_a_room_is_that_rooms_table() -> None:
    assert with_furniture_named("put it on the table in the kitchen", HOUSE) == (
        "put it on the kitchen table")


def test_a_name_the_house_gives_by_a_synonym_counts() -> None:
    assert with_furniture_named("the table in the living room", HOUSE) == "the living room table"


def test_a_kind_that_is_also_a_name_is_the_kind_before_a_room() -> None:
    assert with_furniture_named("the bed in the guest bedroom", HOUSE) == "the guest bed"


def test_furniture_the_house_has_no_name_for_there_stays_as_typed() -> None:
    assert with_furniture_named("the sofa in the kitchen", HOUSE) == "the sofa in the kitchen"


def test_a_thing_in_a_room_stays_as_typed() -> None:
    assert with_furniture_named("the cup in the kitchen", HOUSE) == "the cup in the kitchen"


BESIDE = Lexicon.build(
    TypeHierarchy(),
    (Entity("living_room", "room"), Entity("kitchen", "room"), Entity("living_table", "table"),
     Entity("kitchen_table", "table"), Entity("sofa", "sofa")),
    rooms={"living_table": "living_room", "kitchen_table": "kitchen", "sofa": "living_room"},
)


def test_the_table_next_to_the_sofa_is_the_table_of_the_sofas_room() -> None:
    assert with_furniture_named("put a cup on the table next to the sofa", BESIDE) == (
        "put a cup on the living room table")


def test_furniture_beside_furniture_of_no_known_room_stays_as_typed() -> None:
    assert with_furniture_named("the table next to the sofa", HOUSE) == (
        "the table next to the sofa")
