"""The knowledge base: entities, beliefs and assumptions in SQLite, persistent across runs.

One KnowledgeBase owns one connection (no module-global state). Every public writer
runs in one transaction, so a failure leaves the KB as it was; ``transaction()`` lets a
caller group several writes (nested calls join the outer one), safely from the UI and
one worker thread (kb/transactions.py). Opening a file checks it first (kb/opening.py):
a file that is not a KB of ours is refused untouched; ``exclusive`` (or
``hold_for_task``) holds the file for a task against other processes (kb/lock.py).
"""

from __future__ import annotations

import os
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from pathlib import Path
from types import MappingProxyType

from kb import kinds, opening, schema, upkeep
from kb.describe import describe
from kb.errors import KnowledgeBaseError, KnowledgeBaseInUse
from kb.facts import Fact, check_id
from kb.fileguard import FileKind
from kb.history import Event, HistoryEntry
from kb.ids import mint_base
from kb.lock import HOLD_WAIT_S, TaskLock
from kb.opening import Access
from kb.roles import ENTITY_ARGS, GRIPPER_ARG
from kb.seed import seed_of
from kb.snapshot import Assumption, Belief, Entity, KnowledgeSnapshot, Source
from kb.tables import ASSUMPTIONS, BELIEFS, Tables
from kb.transactions import Transactions
from kb.types import TypeHierarchy
from kb.worldspec import WorldSpec

__all__ = [
    "Access",
    "KnowledgeBase",
    "KnowledgeBaseError",
    "KnowledgeBaseInUse",
    "default_kb_path",
]


def default_kb_path() -> Path:
    """Return $SEMPLAN_KB, else $XDG_DATA_HOME/semplan/kb.sqlite (~/.local/share default)."""
    explicit = os.environ.get("SEMPLAN_KB")
    if explicit:
        return Path(explicit).expanduser()
    data_home = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(data_home).expanduser() / "semplan" / "kb.sqlite"


class KnowledgeBase:
    """What the robot knows, stored in SQLite (``:memory:`` by default)."""

    def __init__(
        self,
        path: str | Path = ":memory:",
        types: TypeHierarchy | None = None,
        *,
        access: Access = Access.WRITE,
        exclusive: bool = False,
        wait_s: float = HOLD_WAIT_S,
    ):
        """Open the KB at ``path``; ``exclusive``: hold it for a task (see ``hold_for_task``).

        A file that is not a KB of ours, or is damaged, read-only or of another
        version, raises KnowledgeBaseError naming the file and the fix; it is left as it is.
        """
        self.types = types or TypeHierarchy()
        self._robot_types = self.types.descendants("robot")
        self.path = str(path)
        self._access = access
        self._hold = TaskLock(Path(self.path).expanduser(), wait_s)
        kind = opening.check_file(self.path, access) if self.path != ":memory:" else None
        if (exclusive or access is Access.REBUILD) and kind is not None:
            self._hold.acquire()
        try:
            self._connection = opening.connect(self.path, kind or FileKind.NEW, access, self.types)
        except BaseException:
            self._hold.release()
            raise
        self._rows = Tables(self._connection)
        self._transactions = Transactions(self._connection, self.path)
        self._generation = self._stored_generation()
        # checked when the file was opened (kb/integrity.py)
        self.types = self.types.with_kinds(kinds.parse_kinds(self._rows.meta(kinds.META_KEY)))

    @classmethod
    def from_world(
        cls, world: WorldSpec, path: str | Path = ":memory:", types: TypeHierarchy | None = None
    ) -> KnowledgeBase:
        """Return a KB at ``path`` wiped and seeded from ``world``."""
        kb = cls(path, types)
        kb.reset(world)
        return kb

    def in_memory_copy(self) -> KnowledgeBase:
        """Return a KB in memory that holds what this one holds: a scratch copy that a
        reader may write to without touching this file (`semplan plan --kb` reads a
        command as the chat would, learning what it tells)."""
        copy = KnowledgeBase(types=self.types)
        with self._transactions.lock:
            self._connection.backup(copy._connection)
        copy._generation = copy._stored_generation()
        with copy._reading():
            learnt = kinds.parse_kinds(copy._rows.meta(kinds.META_KEY))
        copy.types = copy.types.with_kinds(learnt)
        return copy

    def close(self) -> None:
        with self._transactions.lock:
            self._connection.close()
            self._hold.release()

    @contextmanager
    def hold_for_task(self) -> Iterator[KnowledgeBase]:
        """Hold the KB file for a task: another process waits, then is told who holds it.

        Readers (`semplan kb show`, `plan --kb`) are not held up. What the KB holds is
        read afresh when the hold is taken, so a reset before it does not make this
        KB stale; a reset by another process during the hold cannot happen.
        """
        if self.path == ":memory:" or self._hold.held:
            yield self
            return
        self._hold.acquire()
        try:
            self._generation = self._stored_generation()
            yield self
        finally:
            self._hold.release()

    def __enter__(self) -> KnowledgeBase:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- transactions -----------------------------------------------------------

    @contextmanager
    def transaction(self) -> Iterator[None]:
        """Group writes: all of them happen or, on an exception, none (nested calls join).

        A write after another process reset the file is refused: nothing of a task
        that began before the reset lands in the reset KB.
        """
        if self._access is Access.READ:
            raise KnowledgeBaseError(f"the knowledge base {self.path} was opened to read only")
        with self._transactions.run("BEGIN IMMEDIATE", self._require_generation):
            yield

    @contextmanager
    def _reading(self) -> Iterator[None]:
        """Read in one transaction that takes no write lock (so readers do not block)."""
        with self._transactions.run("BEGIN DEFERRED"):
            yield

    def _stored_generation(self) -> str | None:
        with self._reading():
            return self._rows.meta("generation")

    def _require_generation(self) -> None:
        if self._rows.meta("generation") != self._generation:
            raise KnowledgeBaseError(
                f"the knowledge base {self.path} was reset by another process while this"
                " task ran: nothing more of the task is written; start it again"
            )

    # -- the world --------------------------------------------------------------

    def reset(self, world: WorldSpec) -> None:
        """Wipe everything and seed from the house and the ``knowledge`` part of ``world``."""
        if self._access is Access.READ:
            raise KnowledgeBaseError(f"the knowledge base {self.path} was opened to read only")
        seed = seed_of(world)
        rows = self._rows
        # A reset replaces everything, so it needs no check for an earlier reset.
        with self._transactions.run("BEGIN IMMEDIATE"):
            rows.wipe()
            generation = schema.new_generation(self._connection)
            self.types = self.types.with_kinds(dict(world.kinds))
            if world.kinds:
                rows.set_meta(kinds.META_KEY, kinds.kinds_text(dict(world.kinds)))
            for entity in seed.entities:
                self._require_type(entity.type)
                rows.insert_entity(entity)
            rows.set_meta("grippers", ",".join(seed.grippers))
            for fact in seed.beliefs:
                rows.insert_belief(fact, 0.0)
            for assumption in seed.assumptions:
                rows.insert_assumption(assumption.fact, assumption.source, 0.0)
            rows.set_meta("speaker", seed.speaker)
            rows.set_meta("world", world.name)
            rows.set_meta("world_path", str(world.path or ""))
            rows.log(Event.SEEDED, 0.0, detail=f"from world {world.name!r}")
        self._generation = generation

    @property
    def world_name(self) -> str | None:
        """Return the name of the world the KB was seeded from, or None if never seeded."""
        with self._reading():
            return self._rows.meta("world")

    @property
    def grippers(self) -> tuple[str, ...]:
        """Return the robot's gripper ids (plain ids, not entities)."""
        with self._reading():
            value = self._rows.meta("grippers")
        return tuple(value.split(",")) if value else ()

    @property
    def now(self) -> float:
        """Return the latest robot time the KB has been told of."""
        with self._reading():
            return float(self._rows.meta("clock") or 0.0)

    # -- entities ---------------------------------------------------------------

    def add_entity(
        self,
        type: str,
        *,
        id_hint: str | None = None,
        name: str = "",
        assumed: bool = False,
        time: float | None = None,
        exact: bool = False,
    ) -> Entity:
        """Return a new entity with a freshly minted id (``coke_3``; never reused).

        ``exact``: the hint itself is the id where no entity ever had it (a person the
        user names is "lisa", as the house and perception call her, not "lisa_1").
        """
        self._require_type(type)
        with self.transaction():
            base = mint_base(id_hint, type)
            used = self._rows.sql("SELECT 1 FROM used_ids WHERE id = ?", (base,))
            entity_id = base if exact and id_hint and not used else self._rows.mint(base)
            entity = Entity(entity_id, type, name, assumed)
            self._rows.insert_entity(entity)
            detail = f"a {type}" + (", assumed to exist" if assumed else "")
            self._rows.log(Event.ENTITY_ADDED, self._clock(time), entity=entity.id, detail=detail)
            return entity

    def learn_kind(self, kind: str, parent: str = kinds.NEW_KIND_PARENT) -> None:
        """Know ``kind`` from now on, as a kind of ``parent`` ("pen", a thing): a person
        named it, so there are such things (the open world), and its instances may be
        minted, seen and fetched. Kept in the KB file; a reset forgets it."""
        check_id(kind)
        self._require_type(parent)
        if kind in self.types:
            return
        with self.transaction():
            learnt = kinds.parse_kinds(self._rows.meta(kinds.META_KEY))
            learnt[kind] = parent
            self._rows.set_meta(kinds.META_KEY, kinds.kinds_text(learnt))
            self.types = self.types.with_kinds({kind: parent})

    def entity(self, entity_id: str) -> Entity | None:
        with self._reading():
            return self._rows.entity(entity_id)

    def entities(self) -> Mapping[str, Entity]:
        """Return every entity by id, in the order they were added."""
        with self._reading():
            return MappingProxyType({e.id: e for e in self._rows.entities()})

    def remove_entity(self, entity_id: str, time: float | None = None) -> None:
        """Forget an entity and every fact naming it (and it as the speaker)."""
        with self.transaction():
            self._require_entity(entity_id)
            self._rows.delete_entity(entity_id)
            if self._rows.meta("speaker") == entity_id:
                self._rows.set_meta("speaker", None)
            self._rows.log(Event.ENTITY_REMOVED, self._clock(time), entity=entity_id)

    def confirm_entity(
        self, entity_id: str, time: float | None = None, name: str | None = None
    ) -> Entity:
        """Mark an assumed entity as seen to exist and return it; ``name``: what it
        turned out to be called (a personal thing seen by its own label)."""
        with self.transaction():
            entity = self._require_entity(entity_id)
            if entity.assumed:
                self._rows.set_assumed(entity_id, False)
                self._rows.log(Event.ENTITY_CONFIRMED, self._clock(time), entity=entity_id)
            if name is not None and name != entity.name:
                self._rows.set_name(entity_id, name)
            return Entity(entity.id, entity.type, entity.name if name is None else name, False)

    # -- beliefs and assumptions ------------------------------------------------

    def believe(self, fact: Fact, time: float) -> None:
        """Record that the robot saw ``fact`` at ``time``; drop what it rules out."""
        with self.transaction():
            self._check_fact(fact)
            upkeep.believe(self._rows, fact, self._clock(time), self._robots())

    def retract(self, fact: Fact, time: float | None = None) -> bool:
        """Forget a fact shown false (belief and assumption); return True if it was known."""
        with self.transaction():
            now = self._clock(time)
            believed = self._rows.delete(BELIEFS, fact)
            if believed:
                self._rows.log(Event.RETRACTED, now, fact=fact)
            assumed = self._rows.delete(ASSUMPTIONS, fact)
            if assumed:
                self._rows.log(Event.DROPPED, now, fact=fact, detail="shown false")
            return believed or assumed

    def assume(self, fact: Fact, source: Source, time: float = 0.0) -> None:
        """Record an assumption; a fact already believed needs none and is left alone."""
        source = Source(source)
        with self.transaction():
            self._check_fact(fact)
            now = self._clock(time)
            if self._rows.has(BELIEFS, fact):
                return
            if self._rows.insert_assumption(fact, source, now):
                self._rows.log(Event.ASSUMED, now, fact=fact, source=source)

    def drop_assumption(self, fact: Fact, time: float | None = None) -> bool:
        """Give up an assumption; return True if there was one."""
        with self.transaction():
            if not self._rows.delete(ASSUMPTIONS, fact):
                return False
            self._rows.log(Event.DROPPED, self._clock(time), fact=fact, detail="given up")
            return True

    def beliefs(self) -> tuple[Belief, ...]:
        """Return the beliefs in the order they were first seen."""
        with self._reading():
            return tuple(self._rows.beliefs())

    def assumptions(self) -> tuple[Assumption, ...]:
        """Return the assumptions in the order they were made."""
        with self._reading():
            return tuple(self._rows.assumptions())

    def holds(self, fact: Fact) -> bool:
        """Return True if the robot believes ``fact`` (assumptions do not count)."""
        with self._reading():
            return self._rows.has(BELIEFS, fact)

    def is_assumed(self, fact: Fact) -> bool:
        with self._reading():
            return self._rows.has(ASSUMPTIONS, fact)

    # -- searched places, the speaker -------------------------------------------

    def mark_searched(self, place: str) -> None:
        """Record that ``place`` was searched in this task (no new assumption goes there)."""
        with self.transaction():
            self._require_entity(place)
            self._rows.sql("INSERT OR IGNORE INTO searched (place) VALUES (?)", (place,))

    def searched(self) -> frozenset[str]:
        with self._reading():
            return self._rows.searched()

    def clear_searched(self) -> None:
        """Start a new task: no place has been searched in it yet."""
        with self.transaction():
            self._rows.sql("DELETE FROM searched")

    @property
    def speaker(self) -> str | None:
        with self._reading():
            return self._rows.meta("speaker")

    def set_speaker(self, person: str | None, time: float | None = None) -> None:
        """Make ``person`` (a human entity) the one speaking; None: nobody known."""
        with self.transaction():
            if person is not None:
                entity = self._require_entity(person)
                if not self.types.is_a(entity.type, "human"):
                    raise KnowledgeBaseError(f"the speaker must be a person, not {person!r}")
            self._rows.set_meta("speaker", person)
            self._rows.log(Event.SPEAKER, self._clock(time), entity=person)

    # -- reading it all ---------------------------------------------------------

    def snapshot(self) -> KnowledgeSnapshot:
        """Return everything the planner may use, read in one transaction."""
        rows = self._rows
        with self._reading():
            return KnowledgeSnapshot(
                types=self.types,
                entities=MappingProxyType({e.id: e for e in rows.entities()}),
                beliefs=frozenset(rows.beliefs()),
                assumptions=frozenset(rows.assumptions()),
                speaker=rows.meta("speaker"),
                searched=rows.searched(),
            )

    def history(self, limit: int = 50) -> tuple[HistoryEntry, ...]:
        """Return the latest ``limit`` changes, oldest first."""
        with self._reading():
            return tuple(self._rows.history(limit))

    def describe(self, history: int = 10) -> str:
        """Return a readable listing of the knowledge and the latest ``history`` changes."""
        with self._reading():
            return describe(self.snapshot(), self.history(history), self.grippers)

    # -- checks -----------------------------------------------------------------

    def _check_fact(self, fact: Fact) -> None:
        """Refuse a fact naming an unknown entity or gripper."""
        for position in ENTITY_ARGS[fact.pred]:
            arg = fact.args[position]
            if not isinstance(arg, str) or self._rows.entity(arg) is None:
                raise KnowledgeBaseError(f"{fact} names {arg!r}, which the robot does not know")
        gripper = GRIPPER_ARG.get(fact.pred)
        if gripper is not None and fact.args[gripper] not in self.grippers:
            raise KnowledgeBaseError(f"{fact}: {fact.args[gripper]!r} is not a gripper")

    def _require_entity(self, entity_id: str) -> Entity:
        entity = self._rows.entity(entity_id)
        if entity is None:
            raise KnowledgeBaseError(f"unknown entity {entity_id!r}")
        return entity

    def _require_type(self, type_name: str) -> None:
        if type_name not in self.types:
            raise KnowledgeBaseError(f"unknown type {type_name!r}")

    def _robots(self) -> frozenset[str]:
        return self._rows.ids_of_types(self._robot_types)

    def _clock(self, time: float | None) -> float:
        """Return ``time`` (None: the latest known) and advance the KB's clock to it."""
        latest = float(self._rows.meta("clock") or 0.0)
        if time is None:
            return latest
        if time > latest:
            self._rows.set_meta("clock", repr(float(time)))
        return float(time)
