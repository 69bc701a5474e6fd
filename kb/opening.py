"""Open a KB file: decide what it is before touching it, then check what it holds.

The order matters: a file is recognised (kb/fileguard.py) and found writable before
the first write-mode connection, because even switching a file to WAL rewrites its
header. Only then is a new file given our schema, or an existing one checked
(kb/integrity.py). ``rebuild`` (for `semplan kb reset`) replaces the tables of a
damaged or outdated file of ours instead of checking them (or, where SQLite cannot
read the file at all, puts a new KB in its place); a foreign file is refused either way.
"""

from __future__ import annotations

import os
import sqlite3
from collections.abc import Callable
from enum import Enum
from pathlib import Path

from kb import fileguard, integrity, schema
from kb.errors import KnowledgeBaseError, damaged
from kb.fileguard import FileKind
from kb.types import TypeHierarchy

BUSY_TIMEOUT_S = 5.0


class Access(Enum):
    """How a KnowledgeBase uses its file."""

    READ = "read"
    """Read only: no write, no WAL switch, no journal (plan --kb, kb show)."""
    WRITE = "write"
    """Read and write; a new file gets the schema."""
    REBUILD = "rebuild"
    """Write, replacing the tables of a file of ours whatever they hold (kb reset)."""


def check_file(path: str, access: Access) -> FileKind:
    """Return what ``path`` holds; raise for a file semplan must not open this way."""
    file = Path(path).expanduser()
    check = fileguard.inspect(file)
    if check.kind in (FileKind.FOREIGN, FileKind.NOT_SQLITE):
        raise fileguard.refusal(file, check)
    if access is Access.READ:
        if check.kind is FileKind.NEW:
            raise KnowledgeBaseError(f"there is no knowledge base at {path} (no file, or empty)")
        return check.kind
    problem = fileguard.writing_problem(file)
    if problem is not None:
        raise KnowledgeBaseError(problem)
    if check.kind is FileKind.NEW:
        try:
            file.parent.mkdir(parents=True, exist_ok=True)
        except OSError as error:
            raise KnowledgeBaseError(f"{path}: cannot create its folder ({error})") from None
    return check.kind


def connect(path: str, kind: FileKind, access: Access, types: TypeHierarchy) -> sqlite3.Connection:
    """Return a connection to a checked file (or ``:memory:``), its schema made or checked."""
    if path == ":memory:":
        connection = _sqlite(path)
        _in_transaction(connection, "BEGIN IMMEDIATE", lambda: schema.create(connection))
        return connection
    file = Path(path).expanduser()
    if access is Access.READ:
        connection = _sqlite(fileguard.reader_uri(file), uri=True)
    else:
        connection = _sqlite(str(file))
    try:
        if access is Access.REBUILD:
            try:
                _rebuild(connection)
            except sqlite3.DatabaseError as error:
                if not _unreadable(error):
                    raise
                connection.close()
                _replace_unreadable(file)
                connection = _sqlite(str(file))
        elif kind is FileKind.NEW:
            _in_transaction(connection, "BEGIN IMMEDIATE", lambda: _create(connection, file))
        if access is not Access.REBUILD:
            _in_transaction(connection, "BEGIN DEFERRED", lambda: _check(connection, path, types))
        if access is not Access.READ:
            # Only now, the file known good: switching to WAL rewrites the header.
            # WAL lets `semplan kb show` read while a task writes; NORMAL sync survives
            # a crash of the program, which is what a KB needs.
            connection.execute("PRAGMA journal_mode = WAL")
            connection.execute("PRAGMA synchronous = NORMAL")
    except sqlite3.DatabaseError as error:
        connection.close()
        raise _explain(path, access, error) from None
    except BaseException:
        connection.close()
        raise
    return connection


def _create(connection: sqlite3.Connection, file: Path) -> None:
    # Another process may have made the file between the look and this transaction:
    # a KB of ours is used as it is, anything else is still refused.
    if connection.execute("PRAGMA application_id").fetchone()[0] == schema.APPLICATION_ID:
        return
    tables = schema.table_names(connection)
    if tables:
        raise fileguard.refusal(file, fileguard.FileCheck(FileKind.FOREIGN, tables))
    schema.create(connection)


def _rebuild(connection: sqlite3.Connection) -> None:
    def replace() -> None:
        schema.drop(connection)
        schema.create(connection)

    _in_transaction(connection, "BEGIN IMMEDIATE", replace)
    # A schema-1 file may be in WAL mode: the checkpoint puts the new header (with the
    # marker) into the file itself, where the next look reads it.
    connection.execute("PRAGMA wal_checkpoint(TRUNCATE)")


def _unreadable(error: sqlite3.DatabaseError) -> bool:
    """Return True if SQLite cannot read the file's pages (truncated, overwritten)."""
    return "malformed" in str(error) or "not a database" in str(error)


def _replace_unreadable(file: Path) -> None:
    """Put a new KB in place of a file of ours that SQLite cannot read (for kb reset).

    The caller holds the file: no task is writing it. The new KB is made beside it and
    renamed over it, so the path holds the old file or the new one, never half of each.
    """
    fresh = file.with_name(f"{file.name}.new-{os.getpid()}")
    fresh.unlink(missing_ok=True)
    connection = _sqlite(str(fresh))
    try:
        _in_transaction(connection, "BEGIN IMMEDIATE", lambda: schema.create(connection))
    finally:
        connection.close()
    # The old file's journals go first: SQLite would replay them onto the new file.
    for suffix in ("-wal", "-shm", "-journal"):
        Path(f"{file}{suffix}").unlink(missing_ok=True)
    os.replace(fresh, file)


def _check(connection: sqlite3.Connection, path: str, types: TypeHierarchy) -> None:
    integrity.check_version(connection, path)
    integrity.check_rows(connection, types, path)


def _explain(path: str, access: Access, error: sqlite3.DatabaseError) -> KnowledgeBaseError:
    """Return the error for a person: a busy or unwritable file is not a damaged one."""
    text = str(error)
    if "locked" in text or "busy" in text:
        return KnowledgeBaseError(
            f"the knowledge base {path} is busy: another process kept it locked for"
            f" {BUSY_TIMEOUT_S:g} s; try again when it is done"
        )
    if "readonly" in text or "unable to open" in text or "I/O" in text:
        return KnowledgeBaseError(
            f"cannot open the knowledge base {path} ({text}): semplan must be able to read"
            " and write the file and its folder"
        )
    if access is Access.REBUILD:
        return KnowledgeBaseError(
            f"cannot reset the knowledge base {path} in place: SQLite cannot read it ({text});"
            " move the file away, and semplan makes a new one there"
        )
    return damaged(path, f"SQLite cannot read it ({text})")


def _in_transaction(connection: sqlite3.Connection, begin: str, work: Callable[[], None]) -> None:
    connection.execute(begin)
    try:
        work()
    except BaseException:
        if connection.in_transaction:
            connection.execute("ROLLBACK")
        raise
    connection.execute("COMMIT")


def _sqlite(target: str, uri: bool = False) -> sqlite3.Connection:
    try:
        return sqlite3.connect(
            target, check_same_thread=False, isolation_level=None, timeout=BUSY_TIMEOUT_S, uri=uri
        )
    except sqlite3.Error as error:
        raise KnowledgeBaseError(f"{target}: cannot open the knowledge base ({error})") from None
