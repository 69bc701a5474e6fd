"""The SQLite schema of the knowledge base and the mapping between rows and facts.

Facts are stored with one column per argument (a0..a2, NULL past the arity) so the
store can find every fact about an entity; ``key`` is the fact's text, unique because
ids never start with a digit. Row order (rowid) is the order facts were first learnt.
"""

from __future__ import annotations

import sqlite3
from collections.abc import Sequence
from typing import Any

from kb.facts import ARITY, Fact, FactArg, Pred

SCHEMA_VERSION = 1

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


def stored_version(connection: sqlite3.Connection) -> int | None:
    """Return the schema version of an existing KB, or None for a new (empty) file."""
    has_meta = connection.execute(
        "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'meta'"
    ).fetchone()
    if has_meta is None:
        return None
    row = connection.execute("SELECT value FROM meta WHERE key = 'schema_version'").fetchone()
    return None if row is None else int(row[0])


def create(connection: sqlite3.Connection) -> None:
    """Create the tables (in the caller's transaction) and record the schema version."""
    for statement in DDL:
        connection.execute(statement)
    connection.execute(
        "INSERT OR REPLACE INTO meta (key, value) VALUES ('schema_version', ?)",
        (str(SCHEMA_VERSION),),
    )
