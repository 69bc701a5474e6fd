"""Every command that opens a KB says what is wrong with a foreign, damaged or read-only file."""

from __future__ import annotations

import json
import sqlite3
from collections.abc import Iterator
from pathlib import Path

import pytest
from kb_worlds import TINY, write

from chatbot.cli import main
from kb.store import KnowledgeBase

BRING_CUP = json.dumps([{"action": "bring", "object": "cup", "goal": "speaker"}])


@pytest.fixture
def foreign(tmp_path: Path) -> Path:
    path = tmp_path / "x.db"
    with sqlite3.connect(path) as connection:
        connection.execute("CREATE TABLE contacts (name TEXT, phone TEXT)")
        connection.execute("INSERT INTO contacts VALUES ('Ann', '555')")
    connection.close()
    return path


@pytest.fixture
def kb_file(tmp_path: Path) -> Path:
    path = tmp_path / "kb.sqlite"
    assert main(["kb", "reset", "--kb", str(path), "--world", str(write(tmp_path, TINY))]) == 0
    return path


def damage(path: Path) -> None:
    with sqlite3.connect(path) as connection:
        connection.execute("UPDATE beliefs SET pred = 'teleport' WHERE rowid = 1")
    connection.close()


def test_show_on_a_foreign_file_refuses_and_keeps_its_rows(
    foreign: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    before = foreign.read_bytes()
    assert main(["kb", "show", "--kb", str(foreign)]) == 2
    err = capsys.readouterr().err
    assert "cannot open it as a knowledge base" in err and "seeded" not in err
    assert foreign.read_bytes() == before


def test_reset_on_a_foreign_file_refuses_and_keeps_its_rows(
    foreign: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    before = foreign.read_bytes()
    assert main(["kb", "reset", "--kb", str(foreign)]) == 2
    assert "another program's SQLite database (tables contacts)" in capsys.readouterr().err
    assert foreign.read_bytes() == before


def test_show_on_a_damaged_kb_names_the_row_and_the_fix(
    kb_file: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    damage(kb_file)
    assert main(["kb", "show", "--kb", str(kb_file)]) == 2
    err = capsys.readouterr().err
    assert "predicate 'teleport'" in err and f"semplan kb reset --kb {kb_file}" in err
    assert "Traceback" not in err


def test_reset_mends_a_damaged_kb(
    tmp_path: Path, kb_file: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    damage(kb_file)
    assert main(["kb", "reset", "--kb", str(kb_file), "--world", str(tmp_path / "world.yaml")]) == 0
    assert main(["kb", "show", "--kb", str(kb_file)]) == 0
    assert "world 'tiny'" in capsys.readouterr().out


def test_show_reads_a_read_only_kb_without_changing_it(
    kb_file: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    kb_file.chmod(0o444)
    before = kb_file.read_bytes()
    try:
        assert main(["kb", "show", "--kb", str(kb_file)]) == 0
    finally:
        kb_file.chmod(0o644)
    assert kb_file.read_bytes() == before and "world 'tiny'" in capsys.readouterr().out


def test_show_waits_for_nothing_while_a_task_holds_the_kb(
    kb_file: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    with KnowledgeBase(kb_file, exclusive=True):
        assert main(["kb", "show", "--kb", str(kb_file)]) == 0
    assert "world 'tiny'" in capsys.readouterr().out


def test_plan_on_a_damaged_kb_is_an_error_with_the_fix(
    kb_file: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    damage(kb_file)
    assert main(["plan", "--kb", str(kb_file), "--frames", BRING_CUP]) == 2
    data = json.loads(capsys.readouterr().out)
    assert data["status"] == "error" and "predicate 'teleport'" in data["message"]


def test_plan_on_a_foreign_file_leaves_it_untouched(
    foreign: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    before = foreign.read_bytes()
    assert main(["plan", "--kb", str(foreign), "--frames", BRING_CUP]) == 2
    assert "cannot open it as a knowledge base" in json.loads(capsys.readouterr().out)["message"]
    assert foreign.read_bytes() == before


@pytest.fixture
def read_only(kb_file: Path) -> Iterator[Path]:
    kb_file.chmod(0o444)
    yield kb_file
    kb_file.chmod(0o644)


def test_run_on_a_read_only_kb_is_refused_before_the_simulator(
    read_only: Path, tmp_path: Path, capfd: pytest.CaptureFixture[str]
) -> None:
    before = read_only.read_bytes()
    world = str(tmp_path / "world.yaml")
    code = main(["run", "--world", world, "--kb", str(read_only), "--frames", BRING_CUP])
    line = json.loads(capfd.readouterr().out.splitlines()[-1])
    assert code == 2 and "is read-only" in line["reason"]
    assert "internal error" not in line["reason"] and read_only.read_bytes() == before


def test_run_on_a_held_kb_names_the_holder(
    kb_file: Path, tmp_path: Path, capfd: pytest.CaptureFixture[str]
) -> None:
    world = str(tmp_path / "world.yaml")
    with KnowledgeBase(kb_file, exclusive=True):
        code = main(["run", "--world", world, "--kb", str(kb_file), "--frames", BRING_CUP])
    line = json.loads(capfd.readouterr().out.splitlines()[-1])
    assert code == 2 and "is in use by pid" in line["reason"]
