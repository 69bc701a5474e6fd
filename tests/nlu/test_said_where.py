"""Where a person is, said beside the command, is where to look for them first."""

from __future__ import annotations

from nlu_helpers import read

from chatbot.nlu.understand import Understander

Short = tuple[str, str | None, str | None, str | None]


def _frames(understander: Understander, text: str) -> list[Short]:
    result = read(understander, text)
    assert result.ok, result.to_json()
    return [(f.action.value, f.object, f.source, f.goal) for f in result.frames]


def test_a_known_person_said_where_before_the_command(understander: Understander) -> None:
    assert _frames(understander, "Mary is in the kitchen, bring her a coke.") == [
        ("find", "mary", "kitchen", None),
        ("bring", "coke", None, "mary"),
    ]


def test_a_pronoun_after_the_command_stands_for_the_person_it_named(
    understander: Understander,
) -> None:
    got = _frames(understander, "give Alex a cup, he is in the living room")
    assert got == [("find", "alex", "living_room", None), ("give", "cup", None, "alex")]


def test_the_place_of_the_statement_is_not_where_the_thing_is(
    understander: Understander,
) -> None:
    got = _frames(understander, "bring James an apple, he is at the dining table")
    assert ("bring", "apple", None, "james") in got


def test_a_stranger_said_where_is_someone_to_look_for_there(
    understander: Understander,
) -> None:
    result = read(understander, "Peter is in the study, take him a beer")
    assert result.clarify is None and result.strangers == ("peter",)
    assert result.frames[0].source == "study"


def test_who_a_person_is_to_the_speaker_is_no_unknown_word(
    understander: Understander,
) -> None:
    result = read(understander, "My cousin Tom is on the sofa, could you give him a cup?")
    assert result.unread == () and result.strangers == ("tom",)


def test_a_thing_said_where_is_looked_for_there(understander: Understander) -> None:
    assert _frames(understander, "The cup is in the kitchen, bring it to me") == [
        ("bring", "cup", "kitchen", "speaker"),
    ]


def test_there_is_a_thing_somewhere_is_where_to_look(understander: Understander) -> None:
    assert _frames(understander, "there is a beer on the counter, bring it to Mary") == [
        ("bring", "beer", "counter", "mary"),
    ]
