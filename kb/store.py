"""The knowledge base: entities, beliefs and assumptions in SQLite, persistent across runs.

One KnowledgeBase owns one connection (no module-global state). Every public writer
runs in one transaction, so a failure leaves the KB as it was; ``transaction()`` lets a
caller group several writes (nested calls join the outer one). A lock around the
connection makes it safe to share between the UI and one worker thread.
"""

from __future__ import annotations

import os
import sqlite3
import threading
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from pathlib import Path
from types import MappingProxyType
from typing import Any

from kb import schema
from kb.consistency import conflicts
from kb.facts import Fact, FactArg, Pred
from kb.history import Event, HistoryEntry
from kb.ids import mint_base
from kb.seed import seed_of
from kb.snapshot import Assumption, Belief, Entity, KnowledgeSnapshot, Source
from kb.types import TypeHierarchy
from kb.worldspec import WorldSpec

HISTORY_KEPT = 10_000
"""The history keeps this many latest entries; older ones are deleted."""

# Which argument positions of each predicate must be known entities (the others are
# grippers or attribute values such as colours).
ENTITY_ARGS: Mapping[Pred, tuple[int, ...]] = MappingProxyType(
    {
        Pred.IN_ROOM: (0, 1),
        Pred.IS_NEAR: (0, 1),
        Pred.IS_PLACED: (0, 1),
        Pred.IS_HELD: (0, 1),
        Pred.IN_HAND: (0,),
        Pred.EMPTY: (),
        Pred.DOOR: (0, 1, 2),
        Pred.OPEN: (0,),
        Pred.GRASPABLE: (0,),
        Pred.PLACEMENT: (0,),
        Pred.COLOUR: (0,),
        Pred.SIZE: (0,),
        Pred.OWNER: (0, 1),
        Pred.GENDER: (0,),
    }
)
GRIPPER_ARG: Mapping[Pred, int] = MappingProxyType({Pred.IN_HAND: 1, Pred.EMPTY: 0})


class KnowledgeBaseError(ValueError):
    """A request the KB cannot honour (unknown entity, unreadable file); for a person."""


def default_kb_path() -> Path:
    """Return $SEMPLAN_KB, else $XDG_DATA_HOME/semplan/kb.sqlite (~/.local/share default)."""
    explicit = os.environ.get("SEMPLAN_KB")
    if explicit:
        return Path(explicit).expanduser()
    data_home = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(data_home).expanduser() / "semplan" / "kb.sqlite"


class KnowledgeBase:
    """What the robot knows, stored in SQLite (``:memory:`` by default)."""

    def __init__(self, path: str | Path = ":memory:", types: TypeHierarchy | None = None):
        self.types = types or TypeHierarchy()
        self.path = str(path)
        self._lock = threading.RLock()
        self._depth = 0
        self._connection = _connect(self.path)
        try:
            with self.transaction():
                version = schema.stored_version(self._connection)
                if version is None:
                    schema.create(self._connection)
                elif version != schema.SCHEMA_VERSION:
                    raise KnowledgeBaseError(
                        f"{self.path}: written by another version of semplan (schema "
                        f"{version}, this one reads {schema.SCHEMA_VERSION}); move it away"
                    )
        except sqlite3.DatabaseError as error:
            self._connection.close()
            raise KnowledgeBaseError(f"{self.path}: not a knowledge base ({error})") from None
        except KnowledgeBaseError:
            self._connection.close()
            raise

    @classmethod
    def from_world(
        cls, world: WorldSpec, path: str | Path = ":memory:", types: TypeHierarchy | None = None
    ) -> KnowledgeBase:
        """Return a KB at ``path`` wiped and seeded from ``world``."""
        kb = cls(path, types)
        kb.reset(world)
        return kb

    def close(self) -> None:
        with self._lock:
            self._connection.close()

    def __enter__(self) -> KnowledgeBase:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- transactions -------------------------------------------------------------

    @contextmanager
    def transaction(self) -> Iterator[None]:
        """Group writes: all of them happen or, on an exception, none (nested calls join)."""
        with self._lock:
            if self._depth:
                self._depth += 1
                try:
                    yield
                finally:
                    self._depth -= 1
                return
            self._connection.execute("BEGIN IMMEDIATE")
            self._depth = 1
            try:
                yield
            except BaseException:
                self._connection.execute("ROLLBACK")
                raise
            else:
                self._connection.execute("COMMIT")
            finally:
                self._depth = 0

    def _sql(self, statement: str, params: tuple[Any, ...] = ()) -> list[Any]:
        return self._connection.execute(statement, params).fetchall()

    # -- the world ----------------------------------------------------------------

    def reset(self, world: WorldSpec) -> None:
        """Wipe everything and seed from the house and the ``knowledge`` part of ``world``."""
        seed = seed_of(world)
        with self.transaction():
            for table in schema.TABLES:
                if table != "meta":
                    self._sql(f"DELETE FROM {table}")  # constant table names
            self._sql("DELETE FROM meta WHERE key != 'schema_version'")
            self._sql("DELETE FROM sqlite_sequence WHERE name = 'history'")
            for entity in seed.entities:
                self.types.require(entity.type)
                self._insert_entity(entity)
            self._set_meta("grippers", ",".join(seed.grippers))
            self._set_meta("robot", seed.robot)
            for fact in seed.beliefs:
                self._insert_belief(fact, 0.0)
            for assumption in seed.assumptions:
                self._insert_assumption(assumption.fact, assumption.source, 0.0)
            self._set_meta("speaker", seed.speaker)
            self._set_meta("world", world.name)
            self._set_meta("world_path", str(world.path or ""))
            self._log(Event.SEEDED, 0.0, detail=f"from world {world.name!r}")

    @property
    def world_name(self) -> str | None:
        """Return the name of the world the KB was seeded from, or None if never seeded."""
        with self.transaction():
            return self._meta("world")

    @property
    def grippers(self) -> tuple[str, ...]:
        with self.transaction():
            value = self._meta("grippers")
        return tuple(value.split(",")) if value else ()

    @property
    def now(self) -> float:
        """Return the latest robot time the KB has been told of."""
        with self.transaction():
            return float(self._meta("clock") or 0.0)

    # -- entities -----------------------------------------------------------------

    def add_entity(
        self,
        type: str,
        *,
        id_hint: str | None = None,
        name: str = "",
        assumed: bool = False,
        time: float | None = None,
    ) -> Entity:
        """Return a new entity with a freshly minted id (``coke_3``; never reused)."""
        if type not in self.types:
            raise KnowledgeBaseError(f"unknown type {type!r}")
        with self.transaction():
            entity = Entity(self._mint(mint_base(id_hint, type)), type, name, assumed)
            self._insert_entity(entity)
            detail = f"a {type}" + (", assumed to exist" if assumed else "")
            self._log(Event.ENTITY_ADDED, self._clock(time), entity=entity.id, detail=detail)
            return entity

    def entity(self, entity_id: str) -> Entity | None:
        with self.transaction():
            rows = self._sql("SELECT id, type, name, assumed FROM entities WHERE id = ?", (entity_id,))
        return _entity(rows[0]) if rows else None

    def entities(self) -> Mapping[str, Entity]:
        """Return every entity by id, in the order they were added."""
        with self.transaction():
            rows = self._sql("SELECT id, type, name, assumed FROM entities ORDER BY rowid")
        return MappingProxyType({row[0]: _entity(row) for row in rows})

    def remove_entity(self, entity_id: str, time: float | None = None) -> None:
        """Forget an entity and every fact naming it."""
        with self.transaction():
            self._require_entity(entity_id)
            for table in ("beliefs", "assumptions"):
                self._sql(
                    f"DELETE FROM {table} WHERE a0 = ? OR a1 = ? OR a2 = ?", (entity_id,) * 3
                )
            self._sql("DELETE FROM searched WHERE place = ?", (entity_id,))
            self._sql("DELETE FROM entities WHERE id = ?", (entity_id,))
            if self._meta("speaker") == entity_id:
                self._sql("DELETE FROM meta WHERE key = 'speaker'")
            self._log(Event.ENTITY_REMOVED, self._clock(time), entity=entity_id)

    def confirm_entity(self, entity_id: str, time: float | None = None) -> Entity:
        """Mark an assumed entity as seen to exist and return it."""
        with self.transaction():
            entity = self._require_entity(entity_id)
            if entity.assumed:
                self._sql("UPDATE entities SET assumed = 0 WHERE id = ?", (entity_id,))
                self._log(Event.ENTITY_CONFIRMED, self._clock(time), entity=entity_id)
            return Entity(entity.id, entity.type, entity.name, False)

    # -- beliefs and assumptions --------------------------------------------------

    def believe(self, fact: Fact, time: float) -> None:
        """Record that the robot saw ``fact`` at ``time``; drop what it rules out."""
        with self.transaction():
            self._check_fact(fact)
            self._clock(time)
            self._believe(fact, time, because=None)

    def retract(self, fact: Fact, time: float | None = None) -> bool:
        """Forget a fact shown false (belief and assumption); return True if it was known."""
        with self.transaction():
            now = self._clock(time)
            known = False
            if self._delete("beliefs", fact):
                self._log(Event.RETRACTED, now, fact=fact)
                known = True
            if self._delete("assumptions", fact):
                self._log(Event.DROPPED, now, fact=fact, detail="shown false")
                known = True
            return known

    def assume(self, fact: Fact, source: Source, time: float = 0.0) -> None:
        """Record an assumption; a fact already believed needs none and is left alone."""
        with self.transaction():
            self._check_fact(fact)
            now = self._clock(time)
            if self._has("beliefs", fact):
                return
            if self._insert_assumption(fact, Source(source), now):
                self._log(Event.ASSUMED, now, fact=fact, source=Source(source))

    def drop_assumption(self, fact: Fact, time: float | None = None) -> bool:
        """Give up an assumption; return True if there was one."""
        with self.transaction():
            if not self._delete("assumptions", fact):
                return False
            self._log(Event.DROPPED, self._clock(time), fact=fact, detail="given up")
            return True

    def beliefs(self) -> tuple[Belief, ...]:
        """Return the beliefs in the order they were first seen."""
        with self.transaction():
            rows = self._sql(f"SELECT {schema.FACT_COLUMNS}, time FROM beliefs ORDER BY rowid")
        return tuple(Belief(schema.fact_of(row), float(row[4])) for row in rows)

    def assumptions(self) -> tuple[Assumption, ...]:
        with self.transaction():
            rows = self._sql(
                f"SELECT {schema.FACT_COLUMNS}, source, time FROM assumptions ORDER BY rowid"
            )
        return tuple(
            Assumption(schema.fact_of(row), Source(row[4]), float(row[5])) for row in rows
        )

    def holds(self, fact: Fact) -> bool:
        """Return True if the robot believes ``fact`` (assumptions do not count)."""
        with self.transaction():
            return self._has("beliefs", fact)

    def is_assumed(self, fact: Fact) -> bool:
        with self.transaction():
            return self._has("assumptions", fact)

    # -- searched places, the speaker ---------------------------------------------

    def mark_searched(self, place: str) -> None:
        """Record that ``place`` was searched in this task (no new assumption goes there)."""
        with self.transaction():
            self._require_entity(place)
            self._sql("INSERT OR IGNORE INTO searched (place) VALUES (?)", (place,))

    def searched(self) -> frozenset[str]:
        with self.transaction():
            return frozenset(row[0] for row in self._sql("SELECT place FROM searched"))

    def clear_searched(self) -> None:
        """Start a new task: no place has been searched in it yet."""
        with self.transaction():
            self._sql("DELETE FROM searched")

    @property
    def speaker(self) -> str | None:
        with self.transaction():
            return self._meta("speaker")

    def set_speaker(self, person: str | None, time: float | None = None) -> None:
        """Make ``person`` (a human entity) the one speaking; None: nobody known."""
        with self.transaction():
            if person is None:
                self._sql("DELETE FROM meta WHERE key = 'speaker'")
            else:
                entity = self._require_entity(person)
                if not self.types.is_a(entity.type, "human"):
                    raise KnowledgeBaseError(f"the speaker must be a person, not {person!r}")
                self._set_meta("speaker", person)
            self._log(Event.SPEAKER, self._clock(time), entity=person)

    # -- reading it all -----------------------------------------------------------

    def snapshot(self) -> KnowledgeSnapshot:
        """Return everything the planner may use, read in one transaction."""
        with self.transaction():
            return KnowledgeSnapshot(
                types=self.types,
                entities=self.entities(),
                beliefs=frozenset(self.beliefs()),
                assumptions=frozenset(self.assumptions()),
                speaker=self.speaker,
                searched=self.searched(),
            )

    def history(self, limit: int = 50) -> tuple[HistoryEntry, ...]:
        """Return the latest ``limit`` changes, oldest first."""
        with self.transaction():
            rows = self._sql(
                f"SELECT seq, time, event, {schema.FACT_COLUMNS}, entity, source, detail"
                " FROM history ORDER BY seq DESC LIMIT ?",
                (max(limit, 0),),
            )
        return tuple(_history_entry(row) for row in reversed(rows))

    def describe(self, history: int = 10) -> str:
        """Return a readable listing of the knowledge and the latest ``history`` changes."""
        from kb.describe import describe

        with self.transaction():
            return describe(self.snapshot(), self.history(history))

    # -- internals ----------------------------------------------------------------

    def _believe(self, fact: Fact, time: float, because: Fact | None) -> None:
        from kb.upkeep import keep_consistent

        keep_consistent(self, fact, time, because)

    def _check_fact(self, fact: Fact) -> None:
        """Refuse a fact naming an unknown entity or gripper."""
        for position in ENTITY_ARGS[fact.pred]:
            arg = fact.args[position]
            if not isinstance(arg, str) or self._entity_row(arg) is None:
                raise KnowledgeBaseError(f"{fact} names {arg!r}, which the robot does not know")
        position = GRIPPER_ARG.get(fact.pred)
        if position is not None and fact.args[position] not in self.grippers:
            raise KnowledgeBaseError(f"{fact}: {fact.args[position]!r} is not a gripper")

    def _require_entity(self, entity_id: str) -> Entity:
        row = self._entity_row(entity_id)
        if row is None:
            raise KnowledgeBaseError(f"unknown entity {entity_id!r}")
        return _entity(row)

    def _entity_row(self, entity_id: str) -> Any:
        rows = self._sql("SELECT id, type, name, assumed FROM entities WHERE id = ?", (entity_id,))
        return rows[0] if rows else None

    def _insert_entity(self, entity: Entity) -> None:
        self._sql(
            "INSERT INTO entities (id, type, name, assumed) VALUES (?, ?, ?, ?)",
            (entity.id, entity.type, entity.name, int(entity.assumed)),
        )
        self._sql("INSERT OR IGNORE INTO used_ids (id) VALUES (?)", (entity.id,))

    def _mint(self, base: str) -> str:
        counter_key = f"next:{base}"
        number = int(self._meta(counter_key) or 1)
        while self._sql("SELECT 1 FROM used_ids WHERE id = ?", (f"{base}_{number}",)):
            number += 1
        self._set_meta(counter_key, str(number + 1))
        return f"{base}_{number}"

    def _meta(self, key: str) -> str | None:
        rows = self._sql("SELECT value FROM meta WHERE key = ?", (key,))
        return str(rows[0][0]) if rows else None

    def _set_meta(self, key: str, value: str) -> None:
        self._sql("INSERT OR REPLACE INTO meta (key, value) VALUES (?, ?)", (key, value))

    def _clock(self, time: float | None) -> float:
        """Return ``time`` (None: the latest known) and advance the KB's clock to it."""
        latest = float(self._meta("clock") or 0.0)
        if time is None:
            return latest
        if time > latest:
            self._set_meta("clock", repr(float(time)))
        return float(time)

    def _has(self, table: str, fact: Fact) -> bool:
        return bool(self._sql(f"SELECT 1 FROM {table} WHERE key = ?", (str(fact),)))

    def _delete(self, table: str, fact: Fact) -> bool:
        cursor = self._connection.execute(f"DELETE FROM {table} WHERE key = ?", (str(fact),))
        return cursor.rowcount > 0

    def _insert_belief(self, fact: Fact, time: float) -> bool:
        """Store a belief (or refresh its time); return True if it is new."""
        new = not self._has("beliefs", fact)
        self._sql(
            f"INSERT INTO beliefs (key, {schema.FACT_COLUMNS}, time) VALUES (?, ?, ?, ?, ?, ?)"
            " ON CONFLICT (key) DO UPDATE SET time = excluded.time",
            (str(fact), *schema.fact_columns(fact), time),
        )
        return new

    def _insert_assumption(self, fact: Fact, source: Source, time: float) -> bool:
        new = not self._has("assumptions", fact)
        self._sql(
            f"INSERT INTO assumptions (key, {schema.FACT_COLUMNS}, source, time)"
            " VALUES (?, ?, ?, ?, ?, ?, ?)"
            " ON CONFLICT (key) DO UPDATE SET source = excluded.source, time = excluded.time",
            (str(fact), *schema.fact_columns(fact), source.value, time),
        )
        return new

    def _facts_about(self, table: str, args: tuple[FactArg, ...]) -> list[tuple[Fact, Any]]:
        """Return (fact, row) for stored facts whose first two arguments meet ``args``."""
        marks = ", ".join("?" * len(args))
        extra = "time" if table == "beliefs" else "source, time"
        rows = self._sql(
            f"SELECT {schema.FACT_COLUMNS}, {extra} FROM {table}"
            f" WHERE a0 IN ({marks}) OR a1 IN ({marks}) ORDER BY rowid",
            (*args, *args),
        )
        return [(schema.fact_of(row), row) for row in rows]

    def _robots(self) -> frozenset[str]:
        rows = self._sql("SELECT id, type FROM entities")
        return frozenset(r[0] for r in rows if r[1] in self.types and self.types.is_a(r[1], "robot"))

    def _log(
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
        self._sql(
            f"INSERT INTO history (time, event, {schema.FACT_COLUMNS}, entity, source, detail)"
            " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
            (time, event.value, *columns, entity, source.value if source else None, detail),
        )
        self._sql(
            "DELETE FROM history WHERE seq <= (SELECT MAX(seq) FROM history) - ?",
            (HISTORY_KEPT,),
        )


def _connect(path: str) -> sqlite3.Connection:
    if path != ":memory:":
        try:
            Path(path).expanduser().parent.mkdir(parents=True, exist_ok=True)
        except OSError as error:
            raise KnowledgeBaseError(f"{path}: cannot create its folder ({error})") from None
    try:
        connection = sqlite3.connect(
            path, check_same_thread=False, isolation_level=None, timeout=5.0
        )
    except sqlite3.Error as error:
        raise KnowledgeBaseError(f"{path}: cannot open the knowledge base ({error})") from None
    return connection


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
