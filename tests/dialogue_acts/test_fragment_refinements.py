"""A brief reply tells the task's thing better: a narrower kind, a quality, whose it is,
part of a count, and words of doubt or praise that change nothing."""

from __future__ import annotations

from chatbot.dialogue import Dialogue
from kb.frames import Attr, Frame


def _qualities(frame: Frame) -> dict[str, object]:
    return {m.attr.value: m.value for m in frame.modifiers
            if m.of == frame.object and m.attr in (Attr.COLOUR, Attr.SIZE, Attr.OWNER)}


def _count(frame: Frame) -> int:
    return next((int(m.value) for m in frame.modifiers if m.attr is Attr.NUMBER), 1)


def test_a_kind_said_with_a_contraction_narrows_the_thing(dialogue: Dialogue) -> None:
    dialogue.handle("I'm parched")
    reply = dialogue.handle("water's fine")
    assert [f.object for f in reply.frames] == ["water"]


def test_a_hedged_kind_with_a_quality_narrows_and_qualifies(dialogue: Dialogue) -> None:
    dialogue.handle("bring Alex some fruit")
    reply = dialogue.handle("an apple maybe, the green kind")
    assert [f.object for f in reply.frames] == ["apple"]
    assert _qualities(reply.frames[0]) == {"colour": "green"}


def test_i_think_after_a_kind_is_no_speaker(dialogue: Dialogue) -> None:
    dialogue.handle("bring Mary a fruit")
    reply = dialogue.handle("an orange I think")
    assert [(f.object, f.goal) for f in reply.frames] == [("orange", "mary")]


def test_praise_after_a_kind_is_no_size(dialogue: Dialogue) -> None:
    dialogue.handle("bring me something to drink")
    reply = dialogue.handle("a beer would be great")
    assert [f.object for f in reply.frames] == ["beer"] and _qualities(reply.frames[0]) == {}


def test_his_own_says_whose_the_thing_is(dialogue: Dialogue) -> None:
    dialogue.handle("bring Alex a cup")
    reply = dialogue.handle("his own cup, the green one")
    assert [f.goal for f in reply.frames] == ["alex"]
    assert _qualities(reply.frames[0]) == {"colour": "green", "owner": "alex"}


def test_one_of_them_tells_part_of_a_count_apart(dialogue: Dialogue) -> None:
    dialogue.handle("take two apples to alex")
    reply = dialogue.handle("one of them should be green")
    assert [(_count(f), _qualities(f)) for f in reply.frames] == [
        (1, {"colour": "green"}), (1, {})]


def test_any_colour_drops_the_colour_of_the_thing_added(dialogue: Dialogue) -> None:
    dialogue.handle("bring Alex a green apple")
    reply = dialogue.handle("and one for Mary, any colour")
    assert [(f.goal, _qualities(f)) for f in reply.frames] == [
        ("alex", {"colour": "green"}), ("mary", {})]


def test_mine_is_a_quality_of_the_speakers_part(dialogue: Dialogue) -> None:
    dialogue.handle("give James an apple")
    dialogue.handle("Jamie wants one too")
    reply = dialogue.handle("but mine's a green one")
    assert [(f.goal, _qualities(f)) for f in reply.frames] == [
        ("james", {}), ("jamie", {"colour": "green"})]


def test_a_quality_for_a_person_is_said_of_their_part(dialogue: Dialogue) -> None:
    dialogue.handle("bring me two oranges and Mary two oranges")
    reply = dialogue.handle("the big ones for her")
    assert [(f.goal, _qualities(f)) for f in reply.frames][-1] == ("mary", {"size": "big"})


def test_just_the_red_one_of_two_is_one(dialogue: Dialogue) -> None:
    dialogue.handle("Bring both books from the shelf to me.")
    reply = dialogue.handle("No, just the red one.")
    assert [(_count(f), _qualities(f)) for f in reply.frames] == [(1, {"colour": "red"})]


def test_a_kind_not_wanted_of_a_wider_one_leaves_the_task(dialogue: Dialogue) -> None:
    dialogue.handle("I'm so thirsty")
    reply = dialogue.handle("not a coke though, I've had three today")
    assert [f.object for f in reply.frames] == ["drink"]


def test_a_thing_given_to_another_moves_only_that_part(dialogue: Dialogue) -> None:
    dialogue.handle("Bring Mary a water and a pepsi.")
    reply = dialogue.handle("And the pepsi's for Alex, not Mary.")
    assert [(f.object, f.goal) for f in reply.frames] == [("water", "mary"), ("pepsi", "alex")]


def test_a_command_of_order_says_which_part_comes_first(dialogue: Dialogue) -> None:
    dialogue.handle("bring Alex a pepsi and bring Mary a water")
    reply = dialogue.handle("and bring the water first")
    assert [f.object for f in reply.frames] == ["water", "pepsi"]


def test_i_said_corrects_the_place(dialogue: Dialogue) -> None:
    dialogue.handle("go to the kitchen")
    reply = dialogue.handle("i said dining room not kitchen, listen")
    assert [f.goal for f in reply.frames] == ["dining_room"]


def test_one_is_enough_says_one(dialogue: Dialogue) -> None:
    dialogue.handle("bring me two cokes")
    reply = dialogue.handle("one is enough actually")
    assert [_count(f) for f in reply.frames] == [1]
