"""One process holds a KB for a task; others wait, then are told who; no stale write lands."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from kb_worlds import TINY

from kb.facts import Fact
from kb.store import Access, KnowledgeBase, KnowledgeBaseError, KnowledgeBaseInUse
from kb.world import parse_world

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture
def kb_file(tmp_path: Path) -> Path:
    path = tmp_path / "kb.sqlite"
    KnowledgeBase.from_world(parse_world(TINY), path).close()
    return path


def test_a_second_hold_waits_then_names_the_holder(kb_file: Path) -> None:
    with KnowledgeBase(kb_file, exclusive=True):
        began = time.monotonic()
        with pytest.raises(KnowledgeBaseInUse, match=f"in use by pid {os.getpid()}"):
            KnowledgeBase(kb_file, exclusive=True, wait_s=0.3)
        assert time.monotonic() - began >= 0.3


def test_the_hold_ends_when_the_kb_closes(kb_file: Path) -> None:
    KnowledgeBase(kb_file, exclusive=True).close()
    with KnowledgeBase(kb_file, exclusive=True, wait_s=0.1) as kb:
        assert kb.world_name == "tiny"


def test_a_reader_is_not_held_up_by_a_task(kb_file: Path) -> None:
    with KnowledgeBase(kb_file, exclusive=True) as task:
        task.believe(Fact.of("isPlaced", "coke1", "shelf"), 3.0)
        with KnowledgeBase(kb_file, access=Access.READ) as reader:
            assert reader.holds(Fact.of("isPlaced", "coke1", "shelf"))


def test_a_reset_during_a_task_is_refused(kb_file: Path) -> None:
    with KnowledgeBase(kb_file, exclusive=True), pytest.raises(KnowledgeBaseInUse):
        KnowledgeBase(kb_file, access=Access.REBUILD, wait_s=0.1)


def test_a_killed_holder_leaves_the_kb_free(kb_file: Path) -> None:
    holder = subprocess.Popen(
        [
            sys.executable,
            "-c",
            "import sys, time; from kb.store import KnowledgeBase;"
            f"kb = KnowledgeBase({str(kb_file)!r}, exclusive=True); print('held', flush=True);"
            "time.sleep(60)",
        ],
        cwd=REPO,
        stdout=subprocess.PIPE,
        text=True,
    )
    try:
        assert holder.stdout is not None and holder.stdout.readline().strip() == "held"
        with pytest.raises(KnowledgeBaseInUse, match=f"pid {holder.pid}"):
            KnowledgeBase(kb_file, exclusive=True, wait_s=0.1)
    finally:
        holder.send_signal(signal.SIGKILL)
        holder.wait()
    with KnowledgeBase(kb_file, exclusive=True, wait_s=0.5) as kb:
        assert kb.world_name == "tiny"


def test_a_write_after_another_process_reset_the_kb_is_refused(kb_file: Path) -> None:
    with KnowledgeBase(kb_file) as stale:
        with KnowledgeBase(kb_file, access=Access.REBUILD) as resetter:
            resetter.reset(parse_world(TINY))
        with pytest.raises(KnowledgeBaseError, match="was reset by another process"):
            stale.believe(Fact.of("isPlaced", "coke1", "shelf"), 5.0)
    with KnowledgeBase(kb_file) as kb:
        assert not kb.holds(Fact.of("isPlaced", "coke1", "shelf"))


def test_a_kb_that_resets_itself_goes_on_writing(kb_file: Path) -> None:
    with KnowledgeBase(kb_file) as kb:
        kb.reset(parse_world(TINY))
        kb.believe(Fact.of("isPlaced", "coke1", "shelf"), 5.0)
        assert kb.holds(Fact.of("isPlaced", "coke1", "shelf"))


def test_holding_for_a_task_reads_the_reset_before_it(kb_file: Path) -> None:
    with KnowledgeBase(kb_file) as kb:
        with KnowledgeBase(kb_file, access=Access.REBUILD) as resetter:
            resetter.reset(parse_world(TINY))
        with kb.hold_for_task():
            kb.believe(Fact.of("isPlaced", "coke1", "shelf"), 5.0)
            with pytest.raises(KnowledgeBaseInUse):
                KnowledgeBase(kb_file, exclusive=True, wait_s=0.1)
        KnowledgeBase(kb_file, exclusive=True, wait_s=0.1).close()
