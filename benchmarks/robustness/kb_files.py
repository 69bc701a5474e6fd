"""Family "kb_files": foreign, damaged, outdated, read-only and shared knowledge base files.

Every command that opens a KB (`kb show`, `kb reset`, `plan --kb`, `run --kb`) is given
a file it must not trust: another program's SQLite database, one with tables named
like ours, text, random bytes, a KB of ours with one damaged row of each kind, a bad
or other schema version, a read-only file or folder. Each must answer with a message
naming the file and the fix (exit 2), or, where only reading is asked of a read-only
KB, answer as usual, and leave the file byte for byte as it was (``data_lost``
otherwise). `kb reset` must start a damaged KB of ours afresh and refuse a foreign one.
Then several `semplan run --kb K` at once, `kb reset` and `kb show` during a run and a
killed holder: every run reaches its goal or is told the KB "is in use by pid N", no
reset is partly undone, and a run afterwards reaches its goal (else the KB is lost).

    python -m benchmarks.robustness.kb_files   # prints JSON
"""

from __future__ import annotations

import fcntl
import json
import os
import signal
import sqlite3
import subprocess
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import asdict
from pathlib import Path

from benchmarks.robustness.common import (
    SEMPLAN,
    Run,
    Trial,
    file_digest,
    run_semplan,
    semplan_env,
)

FAMILY = "kb_files"
FRAMES = json.dumps([{"action": "bring", "object": "coke", "goal": "speaker"}])
RUN_TIMEOUT_S = 120.0

FOREIGN: dict[str, Callable[[Path], None]] = {}
DAMAGE: dict[str, str] = {
    "unknown predicate": "UPDATE beliefs SET pred = 'teleport' WHERE rowid = 1",
    "bad entity id": "UPDATE entities SET id = 'Coke One!' WHERE rowid = 3",
    "unknown type": "UPDATE entities SET type = 'teapot' WHERE rowid = 3",
    "assumed not 0/1": "UPDATE entities SET assumed = 5 WHERE rowid = 3",
    "fact naming no entity": "UPDATE beliefs SET a0 = 'ghost', key = 'graspable(ghost)'"
    " WHERE rowid = (SELECT min(rowid) FROM beliefs WHERE pred = 'graspable')",
    "bad fact argument": "UPDATE beliefs SET a0 = 'x y' WHERE rowid = 1",
    "time not a number": "UPDATE beliefs SET time = 'soon' WHERE rowid = 1",
    "unknown source": "UPDATE assumptions SET source = 'rumour'",
    "unknown history event": "UPDATE history SET event = 'exploded'",
    "speaker no entity": "UPDATE meta SET value = 'nobody' WHERE key = 'speaker'",
    "clock not a number": "INSERT OR REPLACE INTO meta VALUES ('clock', 'noon')",
    "table dropped": "DROP TABLE searched",
    "schema_version abc": "UPDATE meta SET value = 'abc' WHERE key = 'schema_version'",
    "schema_version 9": "UPDATE meta SET value = '9' WHERE key = 'schema_version'",
    "truncated file": "",
}
"""A damaged KB of ours: one SQL statement on a clean KB ('' : the file cut to 5,000 bytes)."""
COMMANDS: dict[str, list[str]] = {
    "kb show": ["kb", "show"],
    "kb reset": ["kb", "reset"],
    "plan --kb": ["plan", "--frames", FRAMES],
    "run --kb": ["run", "--frames", FRAMES],
}


def foreign(name: str) -> Callable[[Callable[[Path], None]], Callable[[Path], None]]:
    def register(make: Callable[[Path], None]) -> Callable[[Path], None]:
        FOREIGN[name] = make
        return make

    return register


@foreign("another program's SQLite")
def _contacts(path: Path) -> None:
    _sql(
        path,
        "CREATE TABLE contacts (name TEXT, phone TEXT)",
        "INSERT INTO contacts VALUES ('Ann', '1')",
    )


@foreign("another program's SQLite, WAL")
def _notes_wal(path: Path) -> None:
    _sql(
        path,
        "PRAGMA journal_mode = WAL",
        "CREATE TABLE notes (text TEXT)",
        "INSERT INTO notes VALUES ('x')",
    )


@foreign("our table names, no marker")
def _lookalike(path: Path) -> None:
    _sql(
        path,
        "CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT)",
        "CREATE TABLE entities (id TEXT, type TEXT)",
        "INSERT INTO entities VALUES ('mine', 'not yours')",
    )


@foreign("empty SQLite of another program")
def _empty_sqlite(path: Path) -> None:
    _sql(path, "PRAGMA user_version = 7")


@foreign("text file")
def _text(path: Path) -> None:
    path.write_text("shopping list: milk, eggs, coke\n" * 20)


@foreign("random bytes")
def _noise(path: Path) -> None:
    path.write_bytes(bytes((i * 37 + 11) % 256 for i in range(8192)))


def trials(workdir: Path) -> Iterator[Trial]:
    """Run every case of the family under ``workdir``, one Trial each."""
    base = _clean_kb(workdir)
    for case, make in FOREIGN.items():
        for command in COMMANDS:
            file = _fresh(workdir, f"foreign-{case}-{command}") / "x.db"
            make(file)
            yield _refusal(f"{case}: {command}", workdir, file, command, "cannot open it as")
    for case, statement in DAMAGE.items():
        for command in ("kb show", "plan --kb", "run --kb"):
            file = _copy(base, _fresh(workdir, f"damage-{case}-{command}") / "kb.sqlite")
            _damage(file, statement)
            yield _refusal(f"{case}: {command}", workdir, file, command, "semplan kb reset --kb")
        yield _reset_mends(f"{case}: kb reset mends it", workdir, base, statement)
    yield from _read_only(workdir, base)
    yield from _shared(workdir, base)


# -- one file, one command -----------------------------------------------------------


def _refusal(name: str, workdir: Path, file: Path, command: str, fix: str) -> Trial:
    """Exit 2 with a message naming the file and the fix; the file keeps every byte."""
    before = file_digest(file)
    run = _semplan(command, file, workdir)
    lost = file_digest(file) != before
    said = run.stdout + run.stderr
    handled = (
        run.rc == 2 and str(file) in said and fix in said and "seeded" not in said and not lost
    )
    return _trial(name, run, handled, lost, note=_last_words(run))


def _reset_mends(name: str, workdir: Path, base: Path, statement: str) -> Trial:
    """`kb reset` on a damaged KB of ours starts it afresh (asked for); then it is usable."""
    file = _copy(base, _fresh(workdir, f"mend-{name}") / "kb.sqlite")
    _damage(file, statement)
    reset = _semplan("kb reset", file, workdir)
    show = _semplan("kb show", file, workdir)
    handled = reset.rc == 0 and show.rc == 0 and "default_house" in show.stdout
    return _trial(name, reset, handled, lost=show.rc != 0, note=_last_words(reset))


def _read_only(workdir: Path, base: Path) -> Iterator[Trial]:
    """Reading a read-only KB works as usual; writing it is refused before anything starts."""
    for where in ("file", "folder"):
        for command in COMMANDS:
            folder = _fresh(workdir, f"read-only-{where}-{command}")
            file = _copy(base, folder / "kb.sqlite")
            locked = file if where == "file" else folder
            locked.chmod(0o555 if where == "folder" else 0o444)
            before = file_digest(file)
            try:
                run = _semplan(command, file, workdir)
            finally:
                locked.chmod(0o755 if where == "folder" else 0o644)
            lost = file_digest(file) != before
            said = run.stdout + run.stderr
            reads = command in ("kb show", "plan --kb")
            handled = not lost and (
                run.rc == 0 if reads else run.rc == 2 and "read-only" in said and str(file) in said
            )
            name = f"read-only {where}: {command}"
            yield _trial(name, run, handled, lost, note=_last_words(run))


# -- two processes, one KB ------------------------------------------------------------


def _shared(workdir: Path, base: Path) -> Iterator[Trial]:
    for count in (2, 4):
        file = _copy(base, _fresh(workdir, f"concurrent-{count}") / "kb.sqlite")
        runs = _together([lambda kb=file: _semplan("run --kb", kb, workdir)] * count)
        good = all(_reached(r) or _in_use(r) for r in runs) and any(_reached(r) for r in runs)
        after = _semplan("run --kb", file, workdir)
        note = ", ".join(_verdict(r) for r in runs)
        yield _trial(
            f"{count} runs at once on one KB",
            _slowest(runs + [after]),
            good and _reached(after),
            lost=not _reached(after),
            note=note,
        )
    yield _during_a_run(workdir, base, "kb reset")
    yield _during_a_run(workdir, base, "kb show")
    yield _during_a_run(workdir, base, "plan --kb")
    yield _killed_holder(workdir, base)


def _during_a_run(workdir: Path, base: Path, command: str) -> Trial:
    """``command`` while a run holds the KB: a reset waits then is refused (or comes after
    the run, whole); a reader answers at once."""
    file = _copy(base, _fresh(workdir, f"during-{command}") / "kb.sqlite")
    results: list[Run] = []
    task = threading.Thread(target=lambda: results.append(_semplan("run --kb", file, workdir)))
    task.start()
    held = _wait_until_held(file, task.is_alive)
    other = _semplan(command, file, workdir)
    task.join()
    run = results[0]
    after = _semplan("kb show", file, workdir, "--json")
    if command == "kb reset":
        history = json.loads(after.stdout or "{}").get("history", []) if after.rc == 0 else []
        whole = _in_use(other) or (other.rc == 0 and len(history) == 1)
        handled = held and _reached(run) and whole
    else:
        handled = held and _reached(run) and other.rc == 0
    follow = _semplan("run --kb", file, workdir)
    return _trial(
        f"{command} during a run",
        _slowest([run, other, follow]),
        handled and _reached(follow),
        lost=not _reached(follow),
        note=_last_words(other),
    )


def _killed_holder(workdir: Path, base: Path) -> Trial:
    """A run killed while it holds the KB leaves no hold behind."""
    file = _copy(base, _fresh(workdir, "killed-holder") / "kb.sqlite")
    child = subprocess.Popen(
        [*SEMPLAN, *_args("run --kb", file)],
        cwd=workdir,
        env=semplan_env(workdir),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    held = _wait_until_held(file, lambda: child.poll() is None)
    os.killpg(child.pid, signal.SIGKILL)
    child.wait()
    began = time.perf_counter()
    after = _semplan("run --kb", file, workdir)
    waited = time.perf_counter() - began
    return _trial(
        "a killed holder leaves the KB free",
        after,
        held and _reached(after),
        lost=not _reached(after),
        note=f"next run took {waited:.1f} s",
    )


def _together(jobs: list[Callable[[], Run]]) -> list[Run]:
    results: list[Run | None] = [None] * len(jobs)

    def work(index: int) -> None:
        results[index] = jobs[index]()

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(jobs))]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    return [r for r in results if r is not None]


def _wait_until_held(file: Path, running: Callable[[], bool], limit_s: float = 60.0) -> bool:
    """Return True once some process holds ``file``'s task lock; False if ``running`` ends."""
    lock = file.with_name(file.name + ".lock")
    deadline = time.monotonic() + limit_s
    while time.monotonic() < deadline and running():
        if lock.exists():
            fd = os.open(lock, os.O_RDONLY)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                fcntl.flock(fd, fcntl.LOCK_UN)
            except BlockingIOError:
                return True
            finally:
                os.close(fd)
        time.sleep(0.05)
    return False


# -- helpers --------------------------------------------------------------------------


def _args(command: str, file: Path, *extra: str) -> list[str]:
    return [*COMMANDS[command], "--kb", str(file), *extra]


def _semplan(command: str, file: Path, workdir: Path, *extra: str) -> Run:
    return run_semplan(_args(command, file, *extra), workdir, timeout=RUN_TIMEOUT_S)


def _reached(run: Run) -> bool:
    return run.rc == 0 and '"outcome": "reached"' in run.stdout


def _in_use(run: Run) -> bool:
    return run.rc == 2 and "is in use by pid" in run.stdout + run.stderr


def _verdict(run: Run) -> str:
    return "reached" if _reached(run) else "in use" if _in_use(run) else _last_words(run)


def _slowest(runs: list[Run]) -> Run:
    return max(runs, key=lambda r: r.seconds)


def _last_words(run: Run) -> str:
    lines = (run.stdout.strip() or run.stderr.strip()).splitlines()
    return lines[-1][:200] if lines else ""


def _trial(name: str, run: Run, handled: bool, lost: bool, note: str = "") -> Trial:
    return Trial(
        name=name,
        handled=handled and not run.crashed and not run.timed_out,
        crashed=run.crashed,
        hung=run.timed_out,
        data_lost=lost,
        seconds=run.seconds,
        peak_mb=run.peak_mb,
        note=note,
    )


def _clean_kb(workdir: Path) -> Path:
    """Return a KB of the default house made by `semplan kb reset` (the bytes to copy)."""
    file = _fresh(workdir, "base") / "kb.sqlite"
    run = _semplan("kb reset", file, workdir)
    if run.rc != 0:
        raise RuntimeError(f"cannot make the base KB: {run.stderr}")
    return file


def _fresh(workdir: Path, name: str) -> Path:
    folder = workdir / "kb_files" / "".join(c if c.isalnum() else "-" for c in name)
    folder.mkdir(parents=True, exist_ok=True)
    return folder


def _copy(source: Path, target: Path) -> Path:
    target.write_bytes(source.read_bytes())
    return target


def _damage(path: Path, statement: str) -> None:
    if statement:
        _sql(path, statement)
    else:
        path.write_bytes(path.read_bytes()[:5000])


def _sql(path: Path, *statements: str) -> None:
    connection = sqlite3.connect(path)
    try:
        for statement in statements:
            connection.execute(statement)
        connection.commit()
    finally:
        connection.close()


if __name__ == "__main__":
    import tempfile

    with tempfile.TemporaryDirectory() as scratch:
        found = [asdict(t) for t in trials(Path(scratch))]
    print(json.dumps({"family": FAMILY, "trials": found}, indent=1))
