"""Every reader of a person's file refuses bombs and deep nesting with file and line."""

from __future__ import annotations

import argparse
from pathlib import Path

import pytest

from chatbot.commands.common import CommandError, load_events_file
from chatbot.commands.plan import read_frames
from chatbot.transcript import TranscriptError, load_transcript
from kb.world import load_world

TURNS = "turns:\n  - user: bring me a coke\n"


def laughs_under(key: str) -> str:
    """Return a transcript part whose aliases would expand to 9**6 values."""
    lines = [f"{key}:", "  - {do: remove, object: &l0 [x, x, x, x, x, x, x, x, x]}"]
    for level in range(1, 6):
        items = ", ".join([f"*l{level - 1}"] * 9)
        lines.append(f"  - {{do: remove, object: &l{level} [{items}]}}")
    return "\n".join(lines) + "\n"


def write(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def transcript_refusal(path: Path) -> str:
    with pytest.raises(TranscriptError) as caught:
        load_transcript(path)
    return str(caught.value)


def test_a_transcript_with_an_alias_bomb_is_refused_at_its_first_anchor(tmp_path: Path) -> None:
    path = write(tmp_path, "t.yaml", TURNS + laughs_under("events"))
    assert transcript_refusal(path).startswith(f"{path}:4: anchors (&l0)")


def test_a_transcript_with_50000_nested_events_is_refused(tmp_path: Path) -> None:
    path = write(tmp_path, "t.yaml", TURNS + "events:\n  - " + "[" * 50_000 + "]" * 50_000)
    assert transcript_refusal(path).startswith(f"{path}:4: lists and mappings nest more than")


def test_a_transcript_event_with_a_5000_digit_number_names_its_line(tmp_path: Path) -> None:
    text = TURNS + "events:\n  - {when: {step: " + "1" * 5_000 + "}, do: remove, object: c}\n"
    path = write(tmp_path, "t.yaml", text)
    assert transcript_refusal(path).startswith(f"{path}:4: cannot read the value 1111")


def test_a_missing_transcript_cannot_be_read(tmp_path: Path) -> None:
    assert "cannot read it" in transcript_refusal(tmp_path / "nowhere.yaml")


def test_an_events_file_with_an_alias_bomb_is_a_command_error_with_its_line(
    tmp_path: Path,
) -> None:
    path = write(tmp_path, "events.yaml", laughs_under("events").replace("events:\n", ""))
    with pytest.raises(CommandError, match=rf"^{path}:1: anchors \(&l0\)"):
        load_events_file(str(path), load_world())


def test_an_events_file_nested_5000_deep_is_a_command_error(tmp_path: Path) -> None:
    path = write(tmp_path, "events.yaml", "- " + "{a: " * 5_000 + "1" + "}" * 5_000 + "\n")
    with pytest.raises(CommandError, match=rf"^{path}:1: lists and mappings nest"):
        load_events_file(str(path), load_world())


def frames_args(frames: str) -> argparse.Namespace:
    return argparse.Namespace(frames=frames, text=None, world=None)


def test_frames_json_from_a_file_nested_50000_deep_names_the_file(tmp_path: Path) -> None:
    path = write(tmp_path, "frames.json", "[\n" + "[" * 50_000 + "]" * 50_001)
    with pytest.raises(CommandError, match=rf"^{path}:2: lists and objects nest more than"):
        read_frames(frames_args(f"@{path}"))


def test_frames_json_given_inline_nested_5000_deep_is_refused() -> None:
    with pytest.raises(CommandError, match=r"^--frames:1: lists and objects nest"):
        read_frames(frames_args("[" * 5_000 + "]" * 5_000))


def test_a_missing_frames_file_cannot_be_read(tmp_path: Path) -> None:
    with pytest.raises(CommandError, match="cannot read it"):
        read_frames(frames_args(f"@{tmp_path / 'nowhere.json'}"))
