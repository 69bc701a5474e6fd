"""The SQLite schema of the knowledge base and the mapping between rows and facts.

Facts are stored with one column per argument (a0..a2, NULL past the arity) so the
store can find every fact about an entity; ``key`` is the fact's text, unique because
ids never start with a digit. Row order (rowid) is the order facts were first learnt.
"""

from __future__ import annotations

import functools
import secrets
import sqlite3
from collections.abc import Sequence
from typing import Any

from kb.facts import ARITY, Fact, FactArg, Pred

SCHEMA_VERSION = 2
"""2: the file carries semplan's marker (APPLICATION_ID, FORMAT) and a reset generation."""

APPLICATION_ID = 0x53504B42
"""SQLite's application_id in the file header ("SPKB"): how a file says it is a semplan KB."""

FORMAT = "semplan-kb"
"""The ``format`` meta row, the marker readable with SQL."""

DDL = (
    "CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)",
    "CREATE TABLE IF NOT EXISTS entities (id TEXT PRIMARY KEY, type TEXT NOT NULL,"
    " name TEXT NOT NULL, assumed INTEGER NOT NULL)",
    "CREATE TABLE IF NOT EXISTS used_ids (id TEXT PRIMARY KEY)",
    "CREATE TABLE IF NOT EXISTS beliefs (key TEXT PRIMARY KEY, pred TEXT NOT NULL,"
    " a0, a1, a2, time REAL NOT NULL)",
    "CREATE TABLE IF NOT EXISTS assumptions (key TEXT PRIMARY KEY, pred TEXT NOT NULL,"
    " a0, a1, a2, source TEXT NOT NULL, time REAL NOT NULL)",
    "CREATE INDEX IF NOT EXISTS beliefs_a0 ON beliefs (a0)",
    "CREATE INDEX IF NOT EXISTS beliefs_a1 ON beliefs (a1)",
    "CREATE INDEX IF NOT EXISTS assumptions_a0 ON assumptions (a0)",
    "CREATE TABLE IF NOT EXISTS searched (place TEXT PRIMARY KEY)",
    "CREATE TABLE IF NOT EXISTS history (seq INTEGER PRIMARY KEY AUTOINCREMENT,"
    " time REAL NOT NULL, event TEXT NOT NULL, pred TEXT, a0, a1, a2,"
    " entity TEXT, source TEXT, detail TEXT NOT NULL)",
)

TABLES = ("meta", "entities", "used_ids", "beliefs", "assumptions", "searched", "history")

FACT_COLUMNS = "pred, a0, a1, a2"


def fact_columns(fact: Fact) -> tuple[str, FactArg | None, FactArg | None, FactArg | None]:
    """Return (pred, a0, a1, a2) for a fact, None past its arity."""
    padded: list[FactArg | None] = [*fact.args, None, None, None]
    return (fact.pred.value, padded[0], padded[1], padded[2])


def fact_of(row: Sequence[Any]) -> Fact:
    """Return the fact stored in (pred, a0, a1, a2)."""
    pred = Pred(row[0])
    return Fact(pred, tuple(row[1 : 1 + ARITY[pred]]))


def table_names(connection: sqlite3.Connection) -> frozenset[str]:
    """Return the names of the tables in the file."""
    rows = connection.execute("SELECT name FROM sqlite_master WHERE type = 'table'")
    return frozenset(str(row[0]) for row in rows)


def create(connection: sqlite3.Connection) -> None:
    """Create the tables and the marker, in the caller's transaction, with a new generation."""
    # The header's application_id is written in this same transaction, so a file is
    # never left with our tables and without the marker.
    connection.execute(f"PRAGMA application_id = {APPLICATION_ID}")
    for statement in DDL:
        connection.execute(statement)
    connection.executemany(
        "INSERT OR REPLACE INTO meta (key, value) VALUES (?, ?)",
        (("schema_version", str(SCHEMA_VERSION)), ("format", FORMAT)),
    )
    new_generation(connection)


def drop(connection: sqlite3.Connection) -> None:
    """Drop the KB's tables (in the caller's transaction), whatever they hold."""
    for table in TABLES:
        connection.execute(f"DROP TABLE IF EXISTS {table}")
    if "sqlite_sequence" in table_names(connection):
        connection.execute("DELETE FROM sqlite_sequence")


def new_generation(connection: sqlite3.Connection) -> str:
    """Record and return a fresh reset generation (a KB opened before it is stale)."""
    generation = secrets.token_hex(8)
    connection.execute(
        "INSERT OR REPLACE INTO meta (key, value) VALUES ('generation', ?)", (generation,)
    )
    return generation


@functools.cache
def expected_columns() -> dict[str, tuple[str, ...]]:
    """Return each table's column names, as DDL makes them."""
    scratch = sqlite3.connect(":memory:")
    try:
        for statement in DDL:
            scratch.execute(statement)
        return {table: columns_of(scratch, table) for table in TABLES}
    finally:
        scratch.close()


def columns_of(connection: sqlite3.Connection, table: str) -> tuple[str, ...]:
    """Return a table's column names in order (empty if there is no such table)."""
    return tuple(str(row[1]) for row in connection.execute(f"PRAGMA table_info({table})"))
