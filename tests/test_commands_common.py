"""What the JSON commands share: reading a file of scripted sim events."""

from __future__ import annotations

from pathlib import Path

import pytest

from chatbot.commands.common import CommandError, load_events_file
from kb.world import load_world
from sim.script import Do


def test_an_added_object_keeps_its_on_key(tmp_path: Path) -> None:
    events = tmp_path / "events.yaml"
    events.write_text("- {do: add, object: {id: beer2, type: beer, on: dining_table}}\n")
    script = load_events_file(str(events), load_world())
    assert script is not None
    (event,) = script.events
    assert event.do is Do.ADD and event.new_object is not None
    assert event.new_object.on == "dining_table"


def test_no_file_means_no_script() -> None:
    assert load_events_file(None, load_world()) is None


def test_events_that_are_not_a_list_are_refused(tmp_path: Path) -> None:
    events = tmp_path / "events.yaml"
    events.write_text("do: remove\n")
    with pytest.raises(CommandError, match="must be a YAML list"):
        load_events_file(str(events), load_world())
