"""The chat's backend opens its KB like every command: checked first, and held while it runs."""

from __future__ import annotations

import sqlite3
from pathlib import Path

import pytest

from chatbot.backend import SimBackend
from chatbot.session import RerunMode, RerunTarget
from kb.store import KnowledgeBase, KnowledgeBaseError, KnowledgeBaseInUse
from kb.world import default_world_path


def backend(kb_path: Path) -> SimBackend:
    return SimBackend(world_path=None, kb_path=kb_path, rerun=RerunTarget(RerunMode.OFF))


def test_the_chat_refuses_a_foreign_kb_file_untouched(tmp_path: Path) -> None:
    path = tmp_path / "x.db"
    with sqlite3.connect(path) as connection:
        connection.execute("CREATE TABLE contacts (name TEXT)")
    connection.close()
    before = path.read_bytes()
    with pytest.raises(KnowledgeBaseError, match="cannot open it as a knowledge base"):
        backend(path)._rebuild(default_world_path(), forget=False)
    assert path.read_bytes() == before


def test_the_chat_is_told_who_holds_its_kb(tmp_path: Path) -> None:
    path = tmp_path / "kb.sqlite"
    with KnowledgeBase(path, exclusive=True), pytest.raises(KnowledgeBaseInUse):
        backend(path)._rebuild(default_world_path(), forget=False)
