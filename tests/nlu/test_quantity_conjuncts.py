"""A thing joined to a quantity or container phrase is a thing of its own."""

from __future__ import annotations

from nlu_helpers import read

from chatbot.nlu.understand import Understander


def test_a_thing_joined_to_a_quantity_phrase_is_its_own(understander: Understander) -> None:
    result = read(understander, "Give me a couple of apples and an orange.")
    assert result.ok and [f.object for f in result.frames] == ["apple", "orange"]


def test_a_list_typed_without_commas_is_every_thing_in_it(understander: Understander) -> None:
    frames = understander.understand("grab me an apple an orange and a pepsi").frames
    assert [f.object for f in frames] == ["apple", "orange", "pepsi"]


def test_a_thing_each_for_several_people_is_one_for_each(understander: Understander) -> None:
    frames = understander.understand("Give me and Mary a coke each.").frames
    assert [(f.object, f.goal) for f in frames] == [("coke", "speaker"), ("coke", "mary")]


def test_half_a_dozen_is_six(understander: Understander) -> None:
    [frame] = understander.understand("put half a dozen apples on the kitchen table").frames
    assert [m.value for m in frame.modifiers_of("apple") if m.attr.value == "number"] == [6]
