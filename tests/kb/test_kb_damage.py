"""A damaged, outdated or read-only KB of ours is named at open, with the fix, and left as it is."""

from __future__ import annotations

import os
import sqlite3
from collections.abc import Iterator
from pathlib import Path

import pytest
from kb_worlds import TINY

from kb.store import Access, KnowledgeBase, KnowledgeBaseError
from kb.world import parse_world

FIX = r"`semplan kb reset --kb .*` starts it afresh"


@pytest.fixture
def kb_file(tmp_path: Path) -> Path:
    path = tmp_path / "kb.sqlite"
    KnowledgeBase.from_world(parse_world(TINY), path).close()
    return path


def edit(path: Path, statement: str) -> None:
    with sqlite3.connect(path) as connection:
        connection.execute(statement)
    connection.close()


def refused(path: Path, match: str, access: Access = Access.WRITE) -> None:
    before = path.read_bytes()
    with pytest.raises(KnowledgeBaseError, match=match) as error:
        KnowledgeBase(path, access=access)
    assert str(path) in str(error.value)
    assert path.read_bytes() == before


@pytest.mark.parametrize(
    ("statement", "problem"),
    [
        ("UPDATE beliefs SET pred = 'teleport' WHERE rowid = 1", "predicate 'teleport'"),
        ("UPDATE entities SET id = 'Bad Id!' WHERE id = 'cup1'", "id 'Bad Id!'"),
        ("UPDATE entities SET type = 'teapot' WHERE id = 'cup1'", "type 'teapot'"),
        ("UPDATE entities SET assumed = 7 WHERE id = 'cup1'", "assumed = 7"),
        (
            "UPDATE beliefs SET a1 = 'nowhere', key = 'isPlaced(cup1,nowhere)'"
            " WHERE pred = 'isPlaced'",
            "'nowhere', no known entity",
        ),
        ("UPDATE beliefs SET a0 = 'x y' WHERE rowid = 1", "cannot read"),
        ("UPDATE beliefs SET time = 'soon' WHERE rowid = 1", "time 'soon'"),
        ("UPDATE beliefs SET key = 'other' WHERE rowid = 1", "key 'other'"),
        ("UPDATE assumptions SET source = 'rumour'", "source 'rumour'"),
        ("UPDATE history SET event = 'exploded'", "event 'exploded'"),
        ("UPDATE history SET time = 'later' WHERE seq = 1", "entry 1 of history has the time"),
        ("UPDATE history SET pred = 'teleport' WHERE seq = 1", "entry 1 of history .*'teleport'"),
        (
            "UPDATE history SET pred = 'open', a0 = 'Bad!' WHERE seq = 1",
            "entry 1 of history holds a fact semplan cannot read",
        ),
        ("UPDATE meta SET value = 'nobody' WHERE key = 'speaker'", "speaker names 'nobody'"),
        ("UPDATE meta SET value = 'Hand!' WHERE key = 'grippers'", "gripper 'Hand!'"),
        ("INSERT INTO meta VALUES ('clock', 'noon')", "clock holds 'noon'"),
        ("INSERT INTO searched VALUES ('attic')", "'attic', no known entity"),
        ("DELETE FROM meta WHERE key = 'format'", "format mark is missing"),
        ("DROP TABLE searched", "table 'searched' is missing"),
        ("ALTER TABLE entities ADD COLUMN colour TEXT", "table 'entities' has other columns"),
    ],
)
def test_a_damaged_row_is_named_with_the_fix(kb_file: Path, statement: str, problem: str) -> None:
    edit(kb_file, statement)
    refused(kb_file, f"is damaged: .*{problem}.*{FIX}")


def test_a_schema_version_that_is_no_number_is_named(kb_file: Path) -> None:
    edit(kb_file, "UPDATE meta SET value = 'abc' WHERE key = 'schema_version'")
    refused(kb_file, f"schema version is 'abc', not a number.*{FIX}")


def test_a_newer_schema_version_is_named(kb_file: Path) -> None:
    edit(kb_file, "UPDATE meta SET value = '9' WHERE key = 'schema_version'")
    refused(kb_file, f"a newer version of semplan \\(schema 9; .*{FIX}")


def test_a_damaged_kb_is_refused_to_readers_too(kb_file: Path) -> None:
    edit(kb_file, "UPDATE beliefs SET pred = 'teleport' WHERE rowid = 1")
    refused(kb_file, "predicate 'teleport'", access=Access.READ)


def test_a_reset_starts_a_damaged_kb_afresh(kb_file: Path) -> None:
    edit(kb_file, "UPDATE beliefs SET pred = 'teleport'")
    edit(kb_file, "UPDATE meta SET value = 'abc' WHERE key = 'schema_version'")
    with KnowledgeBase(kb_file, access=Access.REBUILD) as kb:
        kb.reset(parse_world(TINY))
    with KnowledgeBase(kb_file) as kb:
        assert kb.world_name == "tiny" and kb.beliefs()


@pytest.fixture
def read_only(kb_file: Path) -> Iterator[Path]:
    kb_file.chmod(0o444)
    yield kb_file
    kb_file.chmod(0o644)


def test_a_read_only_kb_is_refused_for_writing_with_the_fix(read_only: Path) -> None:
    refused(read_only, r"is read-only, so the robot cannot record what it learns: .*chmod u\+w")


def test_a_read_only_kb_can_still_be_read(read_only: Path) -> None:
    before = read_only.read_bytes()
    with KnowledgeBase(read_only, access=Access.READ) as kb:
        assert kb.world_name == "tiny"
    assert read_only.read_bytes() == before


@pytest.fixture
def read_only_folder(kb_file: Path) -> Iterator[Path]:
    folder = kb_file.parent
    folder.chmod(0o555)
    yield kb_file
    folder.chmod(0o755)


def test_a_kb_in_a_read_only_folder_is_refused_for_writing(read_only_folder: Path) -> None:
    refused(read_only_folder, f"the folder {read_only_folder.parent} .* is read-only")


def test_a_kb_in_a_read_only_folder_can_still_be_read(read_only_folder: Path) -> None:
    with KnowledgeBase(read_only_folder, access=Access.READ) as kb:
        assert kb.world_name == "tiny"
    assert sorted(os.listdir(read_only_folder.parent)) == ["kb.sqlite"]


def test_a_new_kb_in_a_read_only_folder_is_refused(tmp_path: Path) -> None:
    tmp_path.chmod(0o555)
    try:
        with pytest.raises(KnowledgeBaseError, match="is read-only"):
            KnowledgeBase(tmp_path / "kb.sqlite")
        assert list(tmp_path.iterdir()) == []
    finally:
        tmp_path.chmod(0o755)


def test_a_truncated_kb_is_named_damaged_with_the_fix(kb_file: Path) -> None:
    kb_file.write_bytes(kb_file.read_bytes()[:5000])
    refused(kb_file, f"is damaged: SQLite cannot read it .*{FIX}")


def test_a_reset_replaces_a_kb_sqlite_cannot_read(kb_file: Path) -> None:
    kb_file.write_bytes(kb_file.read_bytes()[:5000])
    with KnowledgeBase(kb_file, access=Access.REBUILD) as kb:
        kb.reset(parse_world(TINY))
    with KnowledgeBase(kb_file) as kb:
        assert kb.world_name == "tiny" and kb.beliefs()
    assert sorted(p.name for p in kb_file.parent.iterdir()) == ["kb.sqlite", "kb.sqlite.lock"]
