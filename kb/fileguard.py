"""Recognise a knowledge base file before anything writes to it.

A KB carries its own marker: SQLite's application_id in the file header
(``schema.APPLICATION_ID``) and a ``format`` meta row. Only a missing or 0-byte file is
given our schema; any other file without the marker (another program's database, a
file with tables named like ours, text, random bytes) is refused as it is. The look
goes through SQLite's immutable mode, which takes no lock, writes no journal or -shm
file and leaves the journal mode alone, so a refused file keeps every byte.
"""

from __future__ import annotations

import os
import sqlite3
import stat
from dataclasses import dataclass
from enum import Enum
from pathlib import Path

from kb import schema
from kb.errors import KnowledgeBaseError


class FileKind(Enum):
    """What a path holds, as far as the knowledge base is concerned."""

    NEW = "new"
    """Nothing yet (no file, or 0 bytes): semplan may make a KB there."""
    OURS = "ours"
    """A semplan KB (its marker, or the tables and version row of schema 1, before it)."""
    FOREIGN = "foreign"
    """A SQLite database without the marker: another program's."""
    NOT_SQLITE = "not sqlite"
    """Text, random bytes, or a SQLite file whose header is damaged."""


@dataclass(frozen=True)
class FileCheck:
    kind: FileKind
    tables: frozenset[str] = frozenset()
    """The tables of a foreign database (to name them back)."""


def is_new(path: Path) -> bool:
    """Return True if there is no file at ``path`` or it is empty."""
    try:
        return path.stat().st_size == 0 and path.is_file()
    except FileNotFoundError:
        return True


def inspect(path: Path) -> FileCheck:
    """Return what ``path`` holds, without changing it; raise for a folder or unreadable file."""
    if path.is_dir():
        raise KnowledgeBaseError(f"{path} is a folder, not a knowledge base file; give a file")
    if is_new(path):
        return FileCheck(FileKind.NEW)
    try:
        connection = sqlite3.connect(path.absolute().as_uri() + "?immutable=1", uri=True)
    except sqlite3.Error as error:
        raise KnowledgeBaseError(f"cannot read the knowledge base {path} ({error})") from None
    try:
        application_id = connection.execute("PRAGMA application_id").fetchone()[0]
        if application_id == schema.APPLICATION_ID:
            return FileCheck(FileKind.OURS)
        tables = schema.table_names(connection)
        if application_id == 0 and _is_schema_1(connection, tables):
            return FileCheck(FileKind.OURS)
        return FileCheck(FileKind.FOREIGN, tables)
    except sqlite3.DatabaseError as error:
        if "not a database" in str(error):
            return FileCheck(FileKind.NOT_SQLITE)
        # SQLite cannot read past the header (a truncated file): the header still says
        # whose the file is. Read only now, by hand: an open and close of our own could
        # drop the SQLite locks of another connection of this process to this file.
        if _header_application_id(path) == schema.APPLICATION_ID:
            return FileCheck(FileKind.OURS)
        return FileCheck(FileKind.FOREIGN)
    finally:
        connection.close()


def _header_application_id(path: Path) -> int | None:
    try:
        with path.open("rb") as file:
            header = file.read(100)
    except OSError:
        return None
    return int.from_bytes(header[68:72], "big") if len(header) == 100 else None


def refusal(path: Path, check: FileCheck) -> KnowledgeBaseError:
    """Return the error for a file that is not a KB of ours (it is left as it is)."""
    if check.kind is FileKind.NOT_SQLITE:
        what = "it is not a SQLite file"
    elif check.tables & set(schema.TABLES):
        what = "it is a SQLite database with tables named like semplan's but without its marker"
    elif check.tables:
        names = ", ".join(sorted(check.tables)[:6]) + (", ..." if len(check.tables) > 6 else "")
        what = f"it is another program's SQLite database (tables {names})"
    else:
        what = "it is a SQLite database without semplan's marker"
    return KnowledgeBaseError(
        f"{path}: cannot open it as a knowledge base: {what}. semplan left it as it is;"
        " give --kb a new path (semplan makes the knowledge base there), or move the file away"
    )


def writing_problem(path: Path) -> str | None:
    """Return why semplan may not write the KB at ``path`` (a read-only file or folder)."""
    folder = _existing_folder(path)
    if path.exists() and not may_write(path):
        return (
            f"the knowledge base {path} is read-only, so the robot cannot record what it"
            f" learns: make it writable (chmod u+w {path}) or give another --kb"
        )
    if not may_write(folder):
        return (
            f"the folder {folder} of the knowledge base {path} is read-only (SQLite writes"
            f" its journal beside the file): make the folder writable or give a --kb elsewhere"
        )
    return None


def may_write(path: Path) -> bool:
    """Return True if this process may write ``path`` and its mode lets someone write it.

    The mode bits count as well as the access check: root may write anything, but a
    file or folder with no write bit was made read-only on purpose.
    """
    try:
        mode = path.stat().st_mode
    except OSError:
        return False
    return os.access(path, os.W_OK) and bool(stat.S_IMODE(mode) & 0o222)


def reader_uri(path: Path) -> str:
    """Return the SQLite URI that reads ``path`` without ever writing it.

    mode=ro shares the WAL with a task writing the file; a read-only file or folder
    (where SQLite could not make its -shm file) is read immutable: nothing writes it.
    """
    uri = path.absolute().as_uri()
    if may_write(path) and may_write(path.absolute().parent):
        return uri + "?mode=ro"
    return uri + "?immutable=1"


def _is_schema_1(connection: sqlite3.Connection, tables: frozenset[str]) -> bool:
    """Return True for a KB of schema 1 (before the marker): our tables and version row."""
    if not set(schema.TABLES) <= tables or tables - set(schema.TABLES) - {"sqlite_sequence"}:
        return False
    if schema.columns_of(connection, "meta") != schema.expected_columns()["meta"]:
        return False
    row = connection.execute("SELECT value FROM meta WHERE key = 'schema_version'").fetchone()
    return row is not None


def _existing_folder(path: Path) -> Path:
    """Return the nearest folder above ``path`` that exists (a new KB's folders are made)."""
    folder = path.absolute().parent
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    return folder
