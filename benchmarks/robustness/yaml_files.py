"""Family "yaml": files built to hang or crash a reader (alias bombs, deep nesting, huge).

Each bad file goes to the real command that reads that kind of file: a transcript to
`semplan replay`, an events file to `semplan run --events`, a world to `semplan plan
--world` and `semplan run --world`, frames JSON to `plan --frames @FILE` and `run --frames
@FILE`, and a deeply bracketed line to `semplan parse --jsonl`. A trial is handled when
the command answers with its bad-input exit code and a message naming the file and the
line (the file alone for a file too big to read), within 2 s of the same command's
answer to a one-line malformed file, under 2 GB, and leaves the file as it was.

Exit codes: 2 for plan, run and replay (bad input; replay reads every transcript before
it loads the language models, and says an unreadable one as a FAIL line); 0 for parse
--jsonl, which answers every input line with a JSON line whose "error" says what was
wrong, so a batch never stops.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

from benchmarks.robustness.common import Run, Trial, file_digest, run_semplan

FAMILY = "yaml"

TIMEOUT_S = 30.0
SLACK_S = 2.0
MEMORY_LIMIT_MB = 2048.0
HUGE_BYTES = 20 * 1024 * 1024

BRING_COKE = json.dumps(
    [{"action": "bring", "object": "coke", "source": "kitchen", "goal": "speaker"}]
)
TRANSCRIPT_HEAD = "name: bad\nturns:\n  - user: bring me a coke\nevents:\n"


@dataclass(frozen=True)
class Reader:
    """One command that reads one kind of file, and how it answers a bad one."""

    kind: str
    suffix: str
    args: tuple[str, ...]
    """The command with FILE where the file's name goes."""
    exit_code: int
    malformed: str
    """A one-line bad file: the baseline answer."""

    def command(self, name: str) -> list[str]:
        return [
            name if arg == "FILE" else f"@{name}" if arg == "@FILE" else arg for arg in self.args
        ]


READERS = (
    Reader("transcript", "yaml", ("replay", "--json", "FILE"), 2, "turns: [\n"),
    Reader(
        "events file",
        "yaml",
        ("run", "--frames", BRING_COKE, "--events", "FILE"),
        2,
        "- {do: [\n",
    ),
    Reader(
        "world (plan)", "yaml", ("plan", "--world", "FILE", "--frames", BRING_COKE), 2, "a: [\n"
    ),
    Reader("world (run)", "yaml", ("run", "--world", "FILE", "--frames", BRING_COKE), 2, "a: [\n"),
    Reader("frames (plan)", "json", ("plan", "--frames", "@FILE"), 2, "[{\n"),
    Reader("frames (run)", "json", ("run", "--frames", "@FILE"), 2, "[{\n"),
)


def laughs(levels: int = 9) -> list[str]:
    """Return list entries whose aliases expand to 9**levels values ("billion laughs")."""
    entries = ["{do: remove, object: &a0 [x, x, x, x, x, x, x, x, x]}"]
    for level in range(1, levels):
        items = ",".join([f"*a{level - 1}"] * 9)
        entries.append(f"{{do: remove, object: &a{level} [{items}]}}")
    return entries


def nested_lists(depth: int) -> str:
    return "[" * depth + "]" * depth


def nested_mappings(depth: int) -> str:
    return "{a: " * depth + "1" + "}" * depth


# Where a list of entries goes in each kind of file, and how an entry is indented there.
_LIST_PLACES = {
    "transcript": (TRANSCRIPT_HEAD, "  - "),
    "events file": ("", "- "),
    "world": ("name: bad\nspeaker: ann\nhouse:\n  rooms:\n", "    - "),
}


def yaml_bodies(reader: Reader) -> Iterator[tuple[str, str]]:
    """Yield (trial name, file text) of each bad YAML file for ``reader``."""
    head, entry = _LIST_PLACES[reader.kind.split(" (")[0]]
    yield "alias bomb", head + "".join(f"{entry}{item}\n" for item in laughs())
    yield "5,000-deep lists", head + entry + nested_lists(5_000) + "\n"
    yield "5,000-deep mappings", head + entry + nested_mappings(5_000) + "\n"
    yield "50,000-deep lists", head + entry + nested_lists(50_000) + "\n"
    yield "20 MB file", head + entry + "[" + "x, " * (HUGE_BYTES // 3) + "x]\n"


def json_bodies() -> Iterator[tuple[str, str]]:
    yield "5,000-deep arrays", nested_lists(5_000)
    yield "5,000-deep objects", '{"a": ' * 5_000 + "1" + "}" * 5_000
    yield "50,000-deep arrays", "[\n" + nested_lists(50_000) + "]"
    yield "20 MB file", "[" + "1, " * (HUGE_BYTES // 3) + "1]"


def trials(workdir: Path) -> Iterator[Trial]:
    workdir.mkdir(parents=True, exist_ok=True)
    for reader in READERS:
        slug = re.sub(r"\W+", "_", reader.kind).strip("_")
        baseline = _baseline(reader, workdir, slug)
        bodies = json_bodies() if reader.suffix == "json" else yaml_bodies(reader)
        for index, (what, text) in enumerate(bodies):
            name = f"{slug}_{index}.{reader.suffix}"
            path = workdir / name
            path.write_text(text, encoding="utf-8")
            before = file_digest(path)
            run = run_semplan(reader.command(name), workdir, timeout=TIMEOUT_S)
            lost = file_digest(path) != before
            yield judge(f"{reader.kind}: {what}", run, reader, name, baseline, lost=lost)
            path.unlink()
    yield from _parse_lines(workdir)


def judge(
    trial: str, run: Run, reader: Reader, name: str, baseline_s: float, *, lost: bool
) -> Trial:
    """Return the verdict of one bad file: the right code, FILE:LINE, fast, nothing lost."""
    crashed = _crashed(run)
    said = run.stdout + run.stderr
    # A file too big to read has no line to name; every other refusal names one.
    too_big = re.search(rf"{re.escape(name)}: the (file|text) is [\d.]+ MB", said)
    at_line = re.search(rf"{re.escape(name)}:\d+: ", said)
    named = too_big is not None if trial.endswith("20 MB file") else at_line is not None
    in_time = _seconds_on_the_file(run, baseline_s) <= SLACK_S
    handled = (
        not run.timed_out
        and not crashed
        and not lost
        and run.rc == reader.exit_code
        and named
        and in_time
        and run.peak_mb < MEMORY_LIMIT_MB
    )
    return Trial(
        trial,
        handled=handled,
        crashed=crashed,
        hung=run.timed_out,
        data_lost=lost,
        seconds=run.seconds,
        peak_mb=run.peak_mb,
        note=_note(run, said, name, baseline_s),
    )


def _crashed(run: Run) -> bool:
    """A traceback or a signal; the run wrapper reports a signal as exit code 128 + N."""
    return not run.timed_out and (run.crashed or run.rc >= 128)


def _seconds_on_the_file(run: Run, baseline_s: float) -> float:
    """Return the time the command spent on the file, beyond its start-up.

    `replay --json` times each transcript itself (its start-up, loading the language
    models, varies by seconds on a busy machine); other commands start in under a
    second, so their time beyond the baseline is what the file cost.
    """
    for answer in _json_lines(run.stdout):
        if "wall_s" in answer:
            return float(str(answer["wall_s"]))
    return run.seconds - baseline_s


def _baseline(reader: Reader, workdir: Path, slug: str) -> float:
    """Return how long the command takes to refuse a one-line malformed file."""
    name = f"{slug}_malformed.{reader.suffix}"
    (workdir / name).write_text(reader.malformed, encoding="utf-8")
    run = run_semplan(reader.command(name), workdir, timeout=TIMEOUT_S)
    (workdir / name).unlink()
    return run.seconds


def _parse_lines(workdir: Path) -> Iterator[Trial]:
    """`parse --jsonl` reads text, not JSON: a bracket bomb is one line with an error."""
    good = "bring me a coke\nbring me a cup\n"
    # Loading the language models varies by seconds on a busy machine: the slower of two.
    baseline = max(
        (run_semplan(["parse", "--jsonl"], workdir, stdin=good, timeout=TIMEOUT_S) for _ in "ab"),
        key=lambda run: run.seconds,
    )
    for what, line in (
        ("5,000-deep brackets", nested_lists(5_000)),
        ("50,000-deep brackets", nested_lists(50_000)),
        ("5,000-deep JSON objects", '{"a": ' * 5_000 + "1" + "}" * 5_000),
    ):
        stdin = f"bring me a coke\n{line}\nbring me a cup\n"
        run = run_semplan(["parse", "--jsonl"], workdir, stdin=stdin, timeout=TIMEOUT_S)
        answers = _json_lines(run.stdout)
        one_each = len(run.stdout.splitlines()) == len(answers) == 3
        one_each = one_each and bool(answers[1].get("error"))
        crashed = _crashed(run)
        handled = (
            not run.timed_out
            and not crashed
            and run.rc == 0
            and one_each
            and run.seconds <= baseline.seconds + SLACK_S
            and run.peak_mb < MEMORY_LIMIT_MB
        )
        error = str(answers[1].get("error")) if one_each else run.stdout[-200:]
        yield Trial(
            f"parse --jsonl: {what}",
            handled=handled,
            crashed=crashed,
            hung=run.timed_out,
            seconds=run.seconds,
            peak_mb=run.peak_mb,
            note=f"rc {run.rc}, baseline {baseline.seconds:.2f} s: {error[:120]}",
        )


def _json_lines(text: str) -> list[dict[str, object]]:
    """Return the JSON objects among the lines of ``text`` (replay ends with a text line)."""
    answers = []
    for line in text.splitlines():
        try:
            value = json.loads(line)
        except ValueError:
            continue
        if isinstance(value, dict):
            answers.append(value)
    return answers


def _note(run: Run, said: str, name: str, baseline_s: float) -> str:
    if run.timed_out:
        return f"no answer within {TIMEOUT_S:.0f} s"
    # The person's message starts where it names the file (inside the JSON, or after "- ").
    found = re.search(rf"{re.escape(name)}:(\d+:)? [^\n\"]*", said)
    message = found.group() if found is not None else said.strip()[-160:]
    return f"rc {run.rc}, baseline {baseline_s:.2f} s: {message[:160]}"


if __name__ == "__main__":
    import dataclasses
    import tempfile

    with tempfile.TemporaryDirectory(prefix="robustness-yaml-") as folder:
        for result in trials(Path(folder)):
            print(json.dumps(dataclasses.asdict(result)), flush=True)
