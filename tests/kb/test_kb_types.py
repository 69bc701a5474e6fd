"""The type hierarchy: five top types, sub-types, static laws."""

from __future__ import annotations

import pytest

from kb.types import TOP_TYPES, TypeError_, TypeHierarchy


def test_there_are_the_papers_five_top_types() -> None:
    assert set(TOP_TYPES) == {"robot", "human", "furniture", "room", "object"}


def test_a_coke_is_a_drink_and_an_object() -> None:
    assert TypeHierarchy().ancestors("coke") == ("coke", "drink", "object")


def test_the_static_laws_lift_membership_to_the_parent() -> None:
    assert ("coke", "drink") in TypeHierarchy().static_laws()


def test_the_top_of_a_table_is_furniture() -> None:
    assert TypeHierarchy().top("table") == "furniture"


def test_the_descendants_of_drink_include_coke_but_not_apple() -> None:
    below = TypeHierarchy().descendants("drink")
    assert "coke" in below and "apple" not in below


def test_an_unknown_type_is_refused() -> None:
    with pytest.raises(TypeError_):
        TypeHierarchy().ancestors("teapot")


def test_a_hierarchy_that_does_not_reach_a_top_type_is_refused() -> None:
    with pytest.raises(TypeError_):
        TypeHierarchy({"teapot": "kitchenware"})


def test_a_hierarchy_with_a_cycle_is_refused() -> None:
    with pytest.raises(TypeError_):
        TypeHierarchy({"a": "b", "b": "a"})


def test_a_type_name_must_be_an_id() -> None:
    with pytest.raises(ValueError):
        TypeHierarchy({"coke). #program base. :- .": "drink"})
