"""What a KB file must be before semplan writes to it: foreign and other files stay untouched."""

from __future__ import annotations

import sqlite3
from pathlib import Path

import pytest
from kb_worlds import TINY

from kb import schema
from kb.store import Access, KnowledgeBase, KnowledgeBaseError
from kb.world import parse_world


def foreign_db(path: Path, *tables: str, wal: bool = False) -> Path:
    connection = sqlite3.connect(path)
    if wal:
        connection.execute("PRAGMA journal_mode = WAL")
    for table in tables:
        connection.execute(f"CREATE TABLE {table} (key TEXT, value TEXT)")
        connection.execute(f"INSERT INTO {table} VALUES ('a', 'b')")
    connection.commit()
    connection.close()
    return path


def refused_untouched(path: Path, match: str, access: Access = Access.WRITE) -> None:
    before = path.read_bytes()
    with pytest.raises(KnowledgeBaseError, match=match):
        KnowledgeBase(path, access=access)
    assert path.read_bytes() == before
    assert not Path(f"{path}-wal").exists() and not Path(f"{path}.lock").exists()


def test_another_programs_database_is_refused_untouched(tmp_path: Path) -> None:
    path = foreign_db(tmp_path / "photos.db", "albums", "photos")
    refused_untouched(path, r"another program's SQLite database \(tables albums, photos\)")


def test_a_foreign_database_in_wal_mode_is_refused_untouched(tmp_path: Path) -> None:
    path = foreign_db(tmp_path / "notes.db", "notes", wal=True)
    refused_untouched(path, "cannot open it as a knowledge base")


def test_a_database_with_our_table_names_but_no_marker_is_refused(tmp_path: Path) -> None:
    path = foreign_db(tmp_path / "lookalike.db", "meta", "entities", "beliefs")
    refused_untouched(path, "tables named like semplan's but without its marker")


def test_an_empty_sqlite_database_of_another_program_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "empty.db"
    connection = sqlite3.connect(path)
    connection.execute("PRAGMA user_version = 7")
    connection.close()
    refused_untouched(path, "without semplan's marker")


def test_a_text_file_is_refused_untouched(tmp_path: Path) -> None:
    path = tmp_path / "notes.txt"
    path.write_text("shopping list: milk, eggs\n")
    refused_untouched(path, "it is not a SQLite file")


def test_random_bytes_are_refused_untouched(tmp_path: Path) -> None:
    path = tmp_path / "noise.bin"
    path.write_bytes(bytes(range(256)) * 40)
    refused_untouched(path, "it is not a SQLite file")


def test_a_reset_refuses_a_foreign_file_too(tmp_path: Path) -> None:
    path = foreign_db(tmp_path / "photos.db", "photos")
    refused_untouched(path, "another program's", access=Access.REBUILD)


def test_reading_a_foreign_file_is_refused_too(tmp_path: Path) -> None:
    path = foreign_db(tmp_path / "photos.db", "photos")
    refused_untouched(path, "another program's", access=Access.READ)


def test_a_folder_is_no_kb_file(tmp_path: Path) -> None:
    with pytest.raises(KnowledgeBaseError, match="is a folder"):
        KnowledgeBase(tmp_path)


def test_an_empty_file_becomes_a_kb(tmp_path: Path) -> None:
    path = tmp_path / "kb.sqlite"
    path.touch()
    with KnowledgeBase(path) as kb:
        assert kb.world_name is None
    with sqlite3.connect(path) as connection:
        assert connection.execute("PRAGMA application_id").fetchone()[0] == schema.APPLICATION_ID


def test_a_new_kb_carries_the_marker_in_its_header(tmp_path: Path) -> None:
    path = tmp_path / "kb.sqlite"
    KnowledgeBase.from_world(parse_world(TINY), path).close()
    assert int.from_bytes(path.read_bytes()[68:72], "big") == schema.APPLICATION_ID


def test_a_kb_of_schema_1_is_named_an_older_version(tmp_path: Path) -> None:
    path = tmp_path / "old.sqlite"
    connection = sqlite3.connect(path)
    for statement in schema.DDL:
        connection.execute(statement)
    connection.execute("INSERT INTO meta VALUES ('schema_version', '1')")
    connection.commit()
    connection.close()
    refused_untouched(path, r"an older version of semplan \(schema 1; this one reads schema 2\)")


def test_a_reset_starts_a_schema_1_kb_afresh(tmp_path: Path) -> None:
    path = tmp_path / "old.sqlite"
    connection = sqlite3.connect(path)
    for statement in schema.DDL:
        connection.execute(statement)
    connection.execute("INSERT INTO meta VALUES ('schema_version', '1')")
    connection.commit()
    connection.close()
    with KnowledgeBase(path, access=Access.REBUILD) as kb:
        kb.reset(parse_world(TINY))
    with KnowledgeBase(path) as kb:
        assert kb.world_name == "tiny"


def test_a_read_only_open_never_writes_the_file(tmp_path: Path) -> None:
    path = tmp_path / "kb.sqlite"
    KnowledgeBase.from_world(parse_world(TINY), path).close()
    before = path.read_bytes()
    with KnowledgeBase(path, access=Access.READ) as kb:
        assert kb.world_name == "tiny"
        with pytest.raises(KnowledgeBaseError, match="opened to read only"):
            kb.add_entity("cup")
    assert path.read_bytes() == before


def test_a_read_only_open_of_a_missing_file_creates_nothing(tmp_path: Path) -> None:
    with pytest.raises(KnowledgeBaseError, match="there is no knowledge base"):
        KnowledgeBase(tmp_path / "kb.sqlite", access=Access.READ)
    assert list(tmp_path.iterdir()) == []
