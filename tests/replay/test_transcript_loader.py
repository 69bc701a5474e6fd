"""The transcript file format: what loads, and the errors that name file and line."""

from __future__ import annotations

from pathlib import Path

import pytest

from chatbot.transcript import ActionPattern, Outcome, TranscriptError, load_transcript


def write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "t.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def test_a_minimal_transcript_loads_with_the_default_world(tmp_path: Path) -> None:
    transcript = load_transcript(write(tmp_path, "turns:\n  - user: bring me a coke\n"))
    assert transcript.world is None
    assert transcript.turns[0].user == "bring me a coke"


def test_a_single_robot_pattern_becomes_a_tuple(tmp_path: Path) -> None:
    path = write(tmp_path, "turns:\n  - user: hi\n    robot: '(?i)hello'\n")
    assert load_transcript(path).turns[0].robot == ("(?i)hello",)


def test_event_keys_stay_text_even_when_yaml_would_read_a_boolean(tmp_path: Path) -> None:
    path = write(
        tmp_path,
        "events:\n  - {do: add, object: {id: beer2, type: beer, on: dining_table}}\n"
        "turns:\n  - user: hi\n",
    )
    assert load_transcript(path).events[0]["object"]["on"] == "dining_table"


def test_action_patterns_take_wildcards(tmp_path: Path) -> None:
    path = write(tmp_path, "turns:\n  - user: hi\nexpect:\n  actions: ['findObj(_, cupboard)']\n")
    pattern = load_transcript(path).expect.actions[0]
    assert pattern == ActionPattern("findObj", ("_", "cupboard"))
    assert pattern.matches("findObj", ("coke_a1", "cupboard"))
    assert not pattern.matches("findObj", ("coke_a1", "fridge"))


def test_the_outcome_is_read_as_an_enum(tmp_path: Path) -> None:
    path = write(tmp_path, "turns:\n  - user: hi\nexpect:\n  outcome: failed\n")
    assert load_transcript(path).expect.outcome is Outcome.FAILED


def test_an_unknown_key_names_the_file_and_line(tmp_path: Path) -> None:
    path = write(tmp_path, "turns:\n  - user: hi\n    robto: x\n")
    with pytest.raises(TranscriptError, match=r"t\.yaml:3: unknown key 'robto'"):
        load_transcript(path)


def test_a_bad_regular_expression_is_refused_with_its_line(tmp_path: Path) -> None:
    path = write(tmp_path, "turns:\n  - user: hi\n    robot: '(unclosed'\n")
    with pytest.raises(TranscriptError, match=r"t\.yaml:3: .*not a regular expression"):
        load_transcript(path)


def test_a_transcript_without_turns_is_refused(tmp_path: Path) -> None:
    with pytest.raises(TranscriptError, match="at least one turn"):
        load_transcript(write(tmp_path, "name: empty\n"))


def test_malformed_yaml_is_refused_with_its_line(tmp_path: Path) -> None:
    with pytest.raises(TranscriptError, match=r"t\.yaml:\d+: not valid YAML"):
        load_transcript(write(tmp_path, "turns:\n  - user: [unclosed\n"))


def test_a_missing_file_is_a_clear_error(tmp_path: Path) -> None:
    with pytest.raises(TranscriptError, match="cannot read"):
        load_transcript(tmp_path / "nope.yaml")


def test_later_conflicts_are_read_as_action_patterns(tmp_path: Path) -> None:
    path = write(
        tmp_path, "turns:\n  - user: hi\nexpect:\n  later_conflicts: ['findObj(_, counter)']\n"
    )
    assert load_transcript(path).expect.later_conflicts == (
        ActionPattern("findObj", ("_", "counter")),
    )
