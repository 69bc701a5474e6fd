"""Transactions on the KB's one connection, shared by the UI and one worker thread.

A lock around the connection serialises the threads; nested calls join the outer
transaction. A SQLite failure (a full disk, a file made read-only) becomes a
KnowledgeBaseError naming the file, after the transaction is rolled back.
"""

from __future__ import annotations

import sqlite3
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager

from kb.errors import KnowledgeBaseError


class Transactions:
    """Begin, commit and roll back on one connection; ``lock`` guards every use of it."""

    def __init__(self, connection: sqlite3.Connection, path: str) -> None:
        self.connection = connection
        self.path = path
        self.lock = threading.RLock()
        self._depth = 0

    @contextmanager
    def run(self, begin: str, check: Callable[[], None] = lambda: None) -> Iterator[None]:
        """Run the body in one transaction (``begin``), after ``check`` passes in it."""
        with self.lock:
            if self._depth:
                self._depth += 1
                try:
                    yield
                finally:
                    self._depth -= 1
                return
            try:
                self.connection.execute(begin)
            except sqlite3.Error as error:
                raise self._failed(error) from None
            self._depth = 1
            try:
                check()
                yield
            except BaseException as error:
                self._roll_back()
                if isinstance(error, sqlite3.Error):
                    raise self._failed(error) from None
                raise
            else:
                try:
                    self.connection.execute("COMMIT")
                except sqlite3.Error as error:
                    self._roll_back()
                    raise self._failed(error) from None
            finally:
                self._depth = 0

    def _roll_back(self) -> None:
        # SQLite rolls back by itself after some errors (a full disk): then there is
        # no transaction left to roll back.
        if self.connection.in_transaction:
            self.connection.execute("ROLLBACK")

    def _failed(self, error: sqlite3.Error) -> KnowledgeBaseError:
        return KnowledgeBaseError(f"the knowledge base {self.path} failed: {error}")
