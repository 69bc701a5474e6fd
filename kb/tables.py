"""Row-level operations on the KB's SQLite tables, inside the caller's transaction.

KnowledgeBase (kb/store.py) owns the lock and the transactions; this class only reads
and writes rows, so the consistency upkeep (kb/upkeep.py) can share it. Table names in
SQL text come from this module's constants, never from callers' data.
"""

from __future__ import annotations

import sqlite3
from typing import Any

from kb import schema
from kb.facts import Fact, FactArg
from kb.history import Event, HistoryEntry
from kb.snapshot import Assumption, Belief, Entity, Source

HISTORY_KEPT = 10_000
"""The history keeps this many latest entries; older ones are deleted."""

_PRUNE_EVERY = 100

BELIEFS = "beliefs"
ASSUMPTIONS = "assumptions"
_FACT_TABLES = (BELIEFS, ASSUMPTIONS)


class Tables:
    """The KB's rows, read and written through one connection."""

    def __init__(self, connection: sqlite3.Connection) -> None:
        self.connection = connection

    def sql(self, statement: str, params: tuple[Any, ...] = ()) -> list[Any]:
        return self.connection.execute(statement, params).fetchall()

    # -- meta -----------------------------------------------------------------------

    def meta(self, key: str) -> str | None:
        rows = self.sql("SELECT value FROM meta WHERE key = ?", (key,))
        return str(rows[0][0]) if rows else None

    def set_meta(self, key: str, value: str | None) -> None:
        """Set a meta value; None deletes it."""
        if value is None:
            self.sql("DELETE FROM meta WHERE key = ?", (key,))
        else:
            self.sql("INSERT OR REPLACE INTO meta (key, value) VALUES (?, ?)", (key, value))

    def wipe(self) -> None:
        """Delete all knowledge, keeping only the schema version and the format marker."""
        for table in schema.TABLES:
            if table != "meta":
                self.sql(f"DELETE FROM {table}")
        self.sql("DELETE FROM meta WHERE key NOT IN ('schema_version', 'format')")
        self.sql("DELETE FROM sqlite_sequence WHERE name = 'history'")

    # -- entities ---------------------------------------------------------------

    def entity(self, entity_id: str) -> Entity | None:
        rows = self.sql("SELECT id, type, name, assumed FROM entities WHERE id = ?", (entity_id,))
        return _entity(rows[0]) if rows else None

    def entities(self) -> list[Entity]:
        """Return every entity in the order they were added."""
        return [
            _entity(row)
            for row in self.sql("SELECT id, type, name, assumed FROM entities ORDER BY rowid")
        ]

    def ids_of_types(self, types: tuple[str, ...]) -> frozenset[str]:
        """Return the ids of the entities whose type is one of ``types``."""
        marks = ", ".join("?" * len(types))
        rows = self.sql(f"SELECT id FROM entities WHERE type IN ({marks})", types)
        return frozenset(str(row[0]) for row in rows)

    def insert_entity(self, entity: Entity) -> None:
        self.sql(
            "INSERT INTO entities (id, type, name, assumed) VALUES (?, ?, ?, ?)",
            (entity.id, entity.type, entity.name, int(entity.assumed)),
        )
        self.sql("INSERT OR IGNORE INTO used_ids (id) VALUES (?)", (entity.id,))

    def set_assumed(self, entity_id: str, assumed: bool) -> None:
        self.sql("UPDATE entities SET assumed = ? WHERE id = ?", (int(assumed), entity_id))

    def set_name(self, entity_id: str, name: str) -> None:
        self.sql("UPDATE entities SET name = ? WHERE id = ?", (name, entity_id))

    def delete_entity(self, entity_id: str) -> None:
        """Delete an entity, every fact naming it and its searched mark."""
        for table in _FACT_TABLES:
            self.sql(f"DELETE FROM {table} WHERE a0 = ? OR a1 = ? OR a2 = ?", (entity_id,) * 3)
        self.sql("DELETE FROM searched WHERE place = ?", (entity_id,))
        self.sql("DELETE FROM entities WHERE id = ?", (entity_id,))

    def mint(self, base: str) -> str:
        """Return ``base_N`` for the lowest N not used since the last reset, and use it."""
        counter_key = f"next:{base}"
        number = int(self.meta(counter_key) or 1)
        while self.sql("SELECT 1 FROM used_ids WHERE id = ?", (f"{base}_{number}",)):
            number += 1
        self.set_meta(counter_key, str(number + 1))
        return f"{base}_{number}"

    # -- facts ------------------------------------------------------------------

    def has(self, table: str, fact: Fact) -> bool:
        return bool(self.sql(f"SELECT 1 FROM {_table(table)} WHERE key = ?", (str(fact),)))

    def delete(self, table: str, fact: Fact) -> bool:
        """Delete a fact; return True if it was there."""
        cursor = self.connection.execute(f"DELETE FROM {_table(table)} WHERE key = ?", (str(fact),))
        return cursor.rowcount > 0

    def insert_belief(self, fact: Fact, time: float) -> bool:
        """Store a belief (or refresh its time); return True if it is new."""
        new = not self.has(BELIEFS, fact)
        self.sql(
            f"INSERT INTO beliefs (key, {schema.FACT_COLUMNS}, time) VALUES (?, ?, ?, ?, ?, ?)"
            " ON CONFLICT (key) DO UPDATE SET time = excluded.time",
            (str(fact), *schema.fact_columns(fact), time),
        )
        return new

    def insert_assumption(self, fact: Fact, source: Source, time: float) -> bool:
        """Store an assumption (or refresh its source and time); return True if it is new."""
        new = not self.has(ASSUMPTIONS, fact)
        self.sql(
            f"INSERT INTO assumptions (key, {schema.FACT_COLUMNS}, source, time)"
            " VALUES (?, ?, ?, ?, ?, ?, ?)"
            " ON CONFLICT (key) DO UPDATE SET source = excluded.source, time = excluded.time",
            (str(fact), *schema.fact_columns(fact), source.value, time),
        )
        return new

    def beliefs(self) -> list[Belief]:
        """Return the beliefs in the order they were first seen."""
        rows = self.sql(f"SELECT {schema.FACT_COLUMNS}, time FROM beliefs ORDER BY rowid")
        return [Belief(schema.fact_of(row), float(row[4])) for row in rows]

    def assumptions(self) -> list[Assumption]:
        rows = self.sql(
            f"SELECT {schema.FACT_COLUMNS}, source, time FROM assumptions ORDER BY rowid"
        )
        return [Assumption(schema.fact_of(row), Source(row[4]), float(row[5])) for row in rows]

    def facts_touching(self, table: str, ids: tuple[FactArg, ...]) -> list[Fact]:
        """Return the facts whose first or second argument is one of ``ids``."""
        marks = ", ".join("?" * len(ids))
        rows = self.sql(
            f"SELECT {schema.FACT_COLUMNS} FROM {_table(table)}"
            f" WHERE a0 IN ({marks}) OR a1 IN ({marks}) ORDER BY rowid",
            (*ids, *ids),
        )
        return [schema.fact_of(row) for row in rows]

    def room_of(self, thing: str) -> str | None:
        """Return the room the robot believes ``thing`` is in, or None."""
        rows = self.sql("SELECT a1 FROM beliefs WHERE pred = 'inRoom' AND a0 = ?", (thing,))
        return str(rows[0][0]) if rows else None

    # -- searched places --------------------------------------------------------

    def searched(self) -> frozenset[str]:
        return frozenset(row[0] for row in self.sql("SELECT place FROM searched"))

    # -- history ----------------------------------------------------------------

    def log(
        self,
        event: Event,
        time: float,
        *,
        fact: Fact | None = None,
        entity: str | None = None,
        source: Source | None = None,
        detail: str = "",
    ) -> None:
        columns = schema.fact_columns(fact) if fact is not None else (None, None, None, None)
        cursor = self.connection.execute(
            f"INSERT INTO history (time, event, {schema.FACT_COLUMNS}, entity, source, detail)"
            " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
            (time, event.value, *columns, entity, source.value if source else None, detail),
        )
        seq = cursor.lastrowid or 0
        if seq % _PRUNE_EVERY == 0:
            self.sql("DELETE FROM history WHERE seq <= ?", (seq - HISTORY_KEPT,))

    def history(self, limit: int) -> list[HistoryEntry]:
        """Return the latest ``limit`` entries, oldest first."""
        rows = self.sql(
            f"SELECT seq, time, event, {schema.FACT_COLUMNS}, entity, source, detail"
            " FROM history ORDER BY seq DESC LIMIT ?",
            (max(limit, 0),),
        )
        return [_history_entry(row) for row in reversed(rows)]


def _table(name: str) -> str:
    if name not in _FACT_TABLES:
        raise ValueError(f"no fact table {name!r}")
    return name


def _entity(row: Any) -> Entity:
    return Entity(str(row[0]), str(row[1]), str(row[2]), bool(row[3]))


def _history_entry(row: Any) -> HistoryEntry:
    fact = schema.fact_of(row[3:7]) if row[3] is not None else None
    return HistoryEntry(
        seq=int(row[0]),
        time=float(row[1]),
        event=Event(row[2]),
        fact=fact,
        entity=row[7],
        source=Source(row[8]) if row[8] is not None else None,
        detail=str(row[9]),
    )
