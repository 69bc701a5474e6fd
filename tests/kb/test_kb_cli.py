"""`semplan kb show|reset` through chatbot.cli.main, on temporary files."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from kb_worlds import TINY, line_of, tiny, write

from chatbot.cli import main
from kb.facts import Fact
from kb.store import KnowledgeBase


def test_show_on_a_new_kb_seeds_it_and_says_so(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    world = write(tmp_path, TINY)
    assert main(["kb", "show", "--kb", str(tmp_path / "kb.sqlite"), "--world", str(world)]) == 0
    out, err = capsys.readouterr()
    assert "seeded it from world 'tiny'" in err
    assert "seen     isPlaced(cup1,table)" in out and "assumed  isPlaced(coke1,shelf)" in out


def test_show_json_prints_only_json(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    world = write(tmp_path, TINY)
    main(["kb", "show", "--kb", str(tmp_path / "kb.sqlite"), "--world", str(world), "--json"])
    data = json.loads(capsys.readouterr().out)
    assert data["speaker"] == "ann" and data["world"] == "tiny"
    assert {"fact": "isPlaced(coke1,shelf)", "source": "told"}.items() <= data["assumptions"][
        0
    ].items()


def test_show_uses_the_default_house_when_no_world_is_named(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["kb", "show", "--kb", str(tmp_path / "kb.sqlite")]) == 0
    assert "world 'default_house'" in capsys.readouterr().out


def test_reset_forgets_what_the_robot_learnt(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    kb_path, world = tmp_path / "kb.sqlite", write(tmp_path, TINY)
    main(["kb", "reset", "--kb", str(kb_path), "--world", str(world)])
    with KnowledgeBase(kb_path) as kb:
        kb.believe(Fact.of("isPlaced", "coke1", "table"), 4.0)
    assert main(["kb", "reset", "--kb", str(kb_path), "--world", str(world)]) == 0
    with KnowledgeBase(kb_path) as kb:
        assert not kb.holds(Fact.of("isPlaced", "coke1", "table"))
    assert "Reset" in capsys.readouterr().out


def test_a_bad_world_exits_2_naming_file_and_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    text = tiny("type: shelf,", "type: teapot,")
    world = write(tmp_path, text)
    assert main(["kb", "reset", "--kb", str(tmp_path / "kb.sqlite"), "--world", str(world)]) == 2
    assert f"{world}:{line_of(text, 'teapot')}:" in capsys.readouterr().err


def test_a_bad_world_writes_nothing_to_an_existing_kb(tmp_path: Path) -> None:
    kb_path = tmp_path / "kb.sqlite"
    main(["kb", "reset", "--kb", str(kb_path), "--world", str(write(tmp_path, TINY))])
    hostile = write(tmp_path, tiny("{id: cup1,", '{id: "coke). #program base. :- .",'), "bad.yaml")
    assert main(["kb", "reset", "--kb", str(kb_path), "--world", str(hostile)]) == 2
    with KnowledgeBase(kb_path) as kb:
        assert kb.world_name == "tiny" and "cup1" in kb.entities()


def test_a_bad_world_creates_no_kb_file(tmp_path: Path) -> None:
    bad = write(tmp_path, "house: [not, a, mapping]\n")
    assert main(["kb", "show", "--kb", str(tmp_path / "kb.sqlite"), "--world", str(bad)]) == 2
    assert not (tmp_path / "kb.sqlite").exists()


def test_an_unreadable_kb_exits_2_with_a_message(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    junk = tmp_path / "junk.sqlite"
    junk.write_bytes(b"\x00not sqlite\xff" * 100)
    assert main(["kb", "show", "--kb", str(junk)]) == 2
    assert "cannot open it as a knowledge base" in capsys.readouterr().err


def test_kb_without_an_action_prints_usage_and_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["kb"]) == 2
    assert "show" in capsys.readouterr().err
