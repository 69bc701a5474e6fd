"""Check a KB file of ours when it opens: its version, its tables and every row.

A row the store could never have written (an unknown predicate, a bad id, a type
semplan does not know, a fact naming no entity) means the file was edited or damaged.
Finding it here gives one message naming the file, the row and the fix, where reading
it later would raise deep inside a task.
"""

from __future__ import annotations

import math
import sqlite3
from collections.abc import Iterable
from typing import Any

from kb import kinds, schema
from kb.errors import KnowledgeBaseError, damaged, reset_fix
from kb.facts import ARITY, Fact, FactError, Pred, check_id
from kb.history import Event
from kb.roles import ENTITY_ARGS, GRIPPER_ARG
from kb.snapshot import Source
from kb.types import TypeError_, TypeHierarchy


def check_version(connection: sqlite3.Connection, path: str) -> None:
    """Raise unless the file is a KB of this schema version with all its tables."""
    tables = schema.table_names(connection)
    if "meta" not in tables:
        raise damaged(path, "it has no meta table")
    meta = dict(connection.execute("SELECT key, value FROM meta").fetchall())
    raw = meta.get("schema_version")
    if raw is None:
        raise damaged(path, "it records no schema version")
    try:
        version = int(str(raw))
    except ValueError:
        raise damaged(path, f"its schema version is {str(raw)!r}, not a number") from None
    if version != schema.SCHEMA_VERSION:
        age = "an older" if version < schema.SCHEMA_VERSION else "a newer"
        raise KnowledgeBaseError(
            f"the knowledge base {path} was written by {age} version of semplan (schema"
            f" {version}; this one reads schema {schema.SCHEMA_VERSION}): {reset_fix(path)}"
        )
    if meta.get("format") != schema.FORMAT:
        raise damaged(path, "its format mark is missing")
    for table, columns in schema.expected_columns().items():
        if table not in tables:
            raise damaged(path, f"its table {table!r} is missing")
        if schema.columns_of(connection, table) != columns:
            raise damaged(path, f"its table {table!r} has other columns than semplan's")


def check_rows(connection: sqlite3.Connection, types: TypeHierarchy, path: str) -> None:
    """Raise (naming the table and row) for the first row the store could not have written."""
    _RowChecker(connection, types, path).check()


class _RowChecker:
    def __init__(self, connection: sqlite3.Connection, types: TypeHierarchy, path: str):
        self.connection, self.types, self.path = connection, types, path
        self.entities: set[str] = set()
        self.grippers: set[str] = set()

    def fail(self, where: str, problem: str) -> KnowledgeBaseError:
        return damaged(self.path, f"{where} {problem}")

    def rows(self, query: str) -> Iterable[Any]:
        return self.connection.execute(query).fetchall()

    def check(self) -> None:
        self.learn_kinds()
        self.check_entities()
        self.check_meta()
        for table, extra in (("beliefs", ""), ("assumptions", ", source")):
            query = f"SELECT rowid, key, {schema.FACT_COLUMNS}, time{extra} FROM {table}"
            for row in self.rows(query):
                where = f"row {row[0]} of {table}"
                fact = self.fact(where, row[2:6])
                if row[1] != str(fact):
                    raise self.fail(where, f"has key {row[1]!r} for the fact {fact}")
                self.time(where, row[6])
                self.references(where, fact)
                if extra:
                    self.enum(where, "source", row[7], Source)
        for row in self.rows("SELECT rowid, place FROM searched"):
            if row[1] not in self.entities:
                raise self.fail(f"row {row[0]} of searched", f"names {row[1]!r}, no known entity")
        self.check_history()

    def learn_kinds(self) -> None:
        """Take in the kinds the KB learnt from people (kb/kinds.py): its things are of them."""
        rows = list(self.rows(f"SELECT value FROM meta WHERE key = '{kinds.META_KEY}'"))
        try:
            learnt = kinds.parse_kinds(str(rows[0][0]) if rows else None)
            self.types = self.types.with_kinds(learnt)
        except (kinds.KindsError, TypeError_) as error:
            raise self.fail(f"the meta row {kinds.META_KEY}", str(error)) from None

    def check_entities(self) -> None:
        for row in self.rows("SELECT rowid, id, type, name, assumed FROM entities"):
            where = f"row {row[0]} of entities"
            self.an_id(where, "id", row[1])
            self.an_id(where, "type", row[2])
            if row[2] not in self.types:
                raise self.fail(
                    where, f"({row[1]}) has type {row[2]!r}, which semplan does not know"
                )
            if not isinstance(row[3], str):
                raise self.fail(where, f"({row[1]}) has the name {row[3]!r}, not text")
            if row[4] not in (0, 1):
                raise self.fail(where, f"({row[1]}) has assumed = {row[4]!r}, not 0 or 1")
            self.entities.add(row[1])

    def check_meta(self) -> None:
        meta = dict(self.rows("SELECT key, value FROM meta"))
        grippers = str(meta.get("grippers") or "")
        for gripper in grippers.split(",") if grippers else ():
            self.an_id("the meta row grippers", "gripper", gripper)
            self.grippers.add(gripper)
        speaker = meta.get("speaker")
        if speaker is not None and speaker not in self.entities:
            raise self.fail("the meta row speaker", f"names {speaker!r}, no known entity")
        for key, value in meta.items():
            if key == "clock" or key.startswith("next:"):
                kind = float if key == "clock" else int
                try:
                    number = kind(value)
                except (TypeError, ValueError):
                    raise self.fail(
                        f"the meta row {key}", f"holds {value!r}, not a number"
                    ) from None
                if not math.isfinite(number):
                    raise self.fail(f"the meta row {key}", f"holds {value!r}, not a number")

    def check_history(self) -> None:
        # The history may hold 10,000 entries: SQL finds a bad time or detail, and only
        # the distinct events, sources and facts are checked one by one.
        bad = self.rows(
            "SELECT seq, time, detail FROM history WHERE typeof(time) NOT IN ('integer', 'real')"
            " OR abs(time) > 1e308 OR typeof(detail) != 'text' ORDER BY seq LIMIT 1"
        )
        for seq, time, detail in bad:
            self.time(f"entry {seq} of history", time)
            raise self.fail(f"entry {seq} of history", f"has the detail {detail!r}, not text")
        for (event,) in self.rows("SELECT DISTINCT event FROM history"):
            if event not in Event._value2member_map_:
                self.enum(self.first_entry("event IS ?", (event,)), "event", event, Event)
        for (source,) in self.rows("SELECT DISTINCT source FROM history WHERE source NOT NULL"):
            if source not in Source._value2member_map_:
                self.enum(self.first_entry("source IS ?", (source,)), "source", source, Source)
        facts = f"SELECT DISTINCT {schema.FACT_COLUMNS} FROM history WHERE pred NOT NULL"
        for columns in self.rows(facts):
            where = "pred IS ? AND a0 IS ? AND a1 IS ? AND a2 IS ?"
            try:
                self.fact("a history entry", columns)
            except KnowledgeBaseError:
                self.fact(self.first_entry(where, tuple(columns)), columns)

    def first_entry(self, condition: str, params: tuple[Any, ...]) -> str:
        """Return 'entry N of history' for the first entry meeting ``condition``."""
        row = self.connection.execute(
            f"SELECT min(seq) FROM history WHERE {condition}", params
        ).fetchone()
        return f"entry {row[0]} of history"

    # -- one value ----------------------------------------------------------------------

    def fact(self, where: str, columns: Any) -> Fact:
        pred = columns[0]
        if pred not in Pred._value2member_map_:
            raise self.fail(where, f"has the predicate {pred!r}, which semplan does not know")
        arity = ARITY[Pred(pred)]
        if any(value is not None for value in columns[1 + arity :]):
            raise self.fail(where, f"has more arguments than {pred} takes ({arity})")
        try:
            return schema.fact_of(columns)
        except FactError as error:
            raise self.fail(where, f"holds a fact semplan cannot read ({error})") from None

    def references(self, where: str, fact: Fact) -> None:
        for position in ENTITY_ARGS[fact.pred]:
            if fact.args[position] not in self.entities:
                raise self.fail(where, f"({fact}) names {fact.args[position]!r}, no known entity")
        gripper = GRIPPER_ARG.get(fact.pred)
        if gripper is not None and fact.args[gripper] not in self.grippers:
            raise self.fail(where, f"({fact}) names {fact.args[gripper]!r}, which is no gripper")

    def an_id(self, where: str, what: str, value: object) -> None:
        try:
            check_id(value)
        except FactError:
            raise self.fail(where, f"has the {what} {value!r}, which is not a valid id") from None

    def time(self, where: str, value: object) -> None:
        if (
            isinstance(value, bool)
            or not isinstance(value, int | float)
            or not math.isfinite(value)
        ):
            raise self.fail(where, f"has the time {value!r}, not a number")

    def enum(self, where: str, what: str, value: object, kind: type[Event] | type[Source]) -> None:
        if value not in kind._value2member_map_:
            raise self.fail(where, f"has the {what} {value!r}, which semplan does not know")
