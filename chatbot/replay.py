"""Replaying transcripts on the real stack: parser, dialogue, clingo, executive, pybullet.

Each transcript gets a fresh simulated house (its world plus its scripted events) and
a KB that starts from the world, or, with ``before:``, the KB its predecessors left
behind: the paper's scenarios build on what earlier ones saw. The turns are sent in
order (a turn waits until the robot is idle, or with ``after_steps`` until that many
steps of the running task are done); at the end the expectations are checked against
the simulator's ground truth and the actions the robot took. A transcript whose
simulator was made to stop (kill_sim, ...) has no ground truth left: a check that
needs it fails, saying so.
"""

from __future__ import annotations

import re
import time
from dataclasses import dataclass, field
from pathlib import Path

from asp.run.events import Conflict
from chatbot.engine import RobotSession, TaskRecord
from chatbot.nlu.understand import Parser
from chatbot.session import RobotSaid, SessionEvent, StepState, TaskEnded
from chatbot.transcript import (
    Expectations,
    Outcome,
    Transcript,
    TranscriptError,
    load_transcript,
    outcome_for,
)
from kb.frames import ROBOT
from kb.store import KnowledgeBase
from kb.types import TypeHierarchy
from kb.world import load_world
from kb.worldspec import WorldError, WorldSpec
from sim.layout import SimError
from sim.robot import SimRobot
from sim.script import ScriptError, load_script
from sim.truth import TrueThing, Truth

TASK_TIMEOUT_S = 120.0
"""The robot's id in the simulated truth."""
MAX_BEFORE_DEPTH = 8


@dataclass
class ReplayResult:
    """How one transcript went: the failures (none means it passed) and what was said."""

    name: str
    path: Path
    failures: list[str] = field(default_factory=list)
    said: list[str] = field(default_factory=list)
    wall_s: float = 0.0

    @property
    def passed(self) -> bool:
        return not self.failures


@dataclass
class _Run:
    """One transcript's session, the robot lines of the current turn, its tasks."""

    session: RobotSession
    robot: SimRobot
    turn_lines: list[str] = field(default_factory=list)


def replay(path: Path, parser: Parser, *, host: str = "process") -> ReplayResult:
    """Run one transcript file and return its result (never raises for a bad file)."""
    began = time.monotonic()
    result = ReplayResult(name=path.stem, path=path)
    try:
        transcript = load_transcript(path)
        result.name = transcript.name
        _replay_chain(transcript, parser, host, result, kb=None, depth=0)
    except (TranscriptError, WorldError, ScriptError, SimError) as error:
        result.failures.append(str(error))
    result.wall_s = time.monotonic() - began
    return result


def _replay_chain(
    transcript: Transcript,
    parser: Parser,
    host: str,
    result: ReplayResult,
    kb: KnowledgeBase | None,
    depth: int,
) -> KnowledgeBase:
    """Run the transcripts it builds on, then it; return the KB they leave."""
    if depth > MAX_BEFORE_DEPTH:
        raise TranscriptError(f"{transcript.path}: 'before' nests deeper than {MAX_BEFORE_DEPTH}")
    world = load_world(transcript.world)
    for earlier_path in transcript.before:
        earlier = load_transcript(earlier_path)
        kb = _replay_chain(
            earlier, parser, host, ReplayResult(earlier.name, earlier_path), kb, depth + 1
        )
    if kb is None:
        kb = KnowledgeBase.from_world(world)
    if transcript.speaker is not None:
        kb.set_speaker(transcript.speaker)
    _replay_one(transcript, world, kb, parser, host, result)
    return kb


def _replay_one(
    transcript: Transcript,
    world: WorldSpec,
    kb: KnowledgeBase,
    parser: Parser,
    host: str,
    result: ReplayResult,
) -> None:
    try:
        script = load_script(list(transcript.events), world)
    except ScriptError as error:
        raise TranscriptError(f"{transcript.path}:{transcript.events_line}: {error}") from None
    robot = SimRobot(world, script, host=host)
    lines: list[str] = []

    def emit(event: SessionEvent) -> None:
        if isinstance(event, RobotSaid | TaskEnded):
            lines.append(event.text)

    session = RobotSession(kb, parser, robot, emit)
    try:
        for turn in transcript.turns:
            if turn.after_steps is None:
                _wait_idle(session, result, turn.line)
            elif not session.wait_steps(turn.after_steps, TASK_TIMEOUT_S):
                result.failures.append(f"line {turn.line}: the task never reached that step")
            else:
                _wait_for_a_step(session)
            start = len(lines)
            session.handle(turn.user)
            if turn.after_steps is not None:
                time.sleep(0.05)  # let the task thread say what the stop or why produced
            _check_turn(turn.robot, lines[start:], turn.line, turn.user, result)
        _wait_idle(session, result, transcript.expect.line)
        truth: Truth | str
        try:
            truth = robot.truth()
        except RuntimeError as error:  # the simulator is gone: no ground truth to check
            truth = str(error)
        result.failures.extend(check(transcript.expect, session.tasks, truth, lines, kb.types))
    finally:
        session.close()
        result.said.extend(lines)


def _wait_for_a_step(session: RobotSession) -> None:
    """Wait until a step of the running task is under way, or the task has ended.

    A line the chat saved mid-task was said while the robot was at a step: a why asked
    as the plan showed must not reach the planner still at work ("I am not doing
    anything"), nor a stop land before the step the person saw begin.
    """
    deadline = time.monotonic() + TASK_TIMEOUT_S
    while session.busy and time.monotonic() < deadline:
        if any(row.status is StepState.RUNNING for row in session.views.rows):
            return
        time.sleep(0.01)


def _wait_idle(session: RobotSession, result: ReplayResult, line: int) -> None:
    if not session.wait_idle(TASK_TIMEOUT_S):
        session.stop()
        session.wait_idle(30)
        result.failures.append(f"line {line}: the task did not end within {TASK_TIMEOUT_S:.0f} s")


def _check_turn(
    patterns: tuple[str, ...], lines: list[str], line: int, user: str, result: ReplayResult
) -> None:
    for pattern in patterns:
        if not any(re.search(pattern, said) for said in lines):
            heard = " | ".join(lines) or "nothing"
            result.failures.append(
                f"line {line}: after {user!r} the robot said {heard!r}, "
                f"nothing matching {pattern!r}"
            )


def check(
    expect: Expectations,
    tasks: list[TaskRecord],
    truth: Truth | str,
    said: list[str],
    types: TypeHierarchy,
) -> list[str]:
    """Return what the expectations find wrong (empty: all hold).

    ``truth`` is the simulator's ground truth, or why there is none.
    """
    problems: list[str] = []
    if isinstance(truth, Truth):
        problems.extend(_check_truth(expect, truth, types))
    elif expect.needs_truth:
        problems.append(f"cannot check held, placed or robot: {truth}")
    actions = [a for task in tasks for a in task.actions]
    problems.extend(_check_actions(expect, actions))
    problems.extend(_check_later_conflicts(expect, [c for t in tasks for c in t.conflicts]))
    if expect.searched is not None:
        searched = [p for task in tasks if task.outcome for p in task.outcome.searched]
        if searched != list(expect.searched):
            problems.append(f"searched {searched}, expected {list(expect.searched)}")
    problems.extend(_check_words(expect, tasks, said))
    if expect.outcome is not None:
        got = _outcome_of(tasks)
        if got is not expect.outcome:
            reason = next((t.outcome.reason for t in reversed(tasks) if t.outcome), "")
            problems.append(f"outcome {got.value} ({reason}), expected {expect.outcome.value}")
    return problems


def _check_truth(expect: Expectations, truth: Truth, types: TypeHierarchy) -> list[str]:
    problems: list[str] = []

    def is_a(kind: str, wanted: str) -> bool:
        return kind in types and types.is_a(kind, wanted)

    def fits(thing: TrueThing, kind: str, colour: str | None, size: str | None) -> bool:
        return (
            is_a(thing.type, kind)
            and colour in (None, thing.colour)
            and size in (None, thing.size)
        )

    for held in expect.held:
        count = sum(1 for t in truth.held_by(held.by) if fits(t, held.type, held.colour, held.size))
        if count < held.count:
            what = _looks(held.type, held.colour, held.size)
            problems.append(f"{held.by} holds {count} {what}, expected at least {held.count}")
    for placed in expect.placed:
        count = sum(
            1
            for t in truth.placed_on(placed.on)
            if fits(t, placed.type, placed.colour, placed.size)
        )
        if count < placed.count:
            what = _looks(placed.type, placed.colour, placed.size)
            problems.append(f"{count} {what} on {placed.on}, expected at least {placed.count}")
    if expect.robot_room is not None and truth.robot_room != expect.robot_room:
        problems.append(f"the robot is in {truth.robot_room}, expected {expect.robot_room}")
    if expect.robot_near is not None and truth.robot_near != expect.robot_near:
        problems.append(f"the robot is near {truth.robot_near}, expected {expect.robot_near}")
    if expect.robot_holding is not None:
        holding = sorted(t.type for t in truth.held_by(ROBOT))
        wanted = list(expect.robot_holding)
        unmatched = [w for w in wanted if not any(is_a(h, w) for h in holding)]
        if len(holding) != len(wanted) or unmatched:
            problems.append(
                f"the robot holds {holding or 'nothing'}, expected {wanted or 'nothing'}"
            )
    return problems


def _check_words(expect: Expectations, tasks: list[TaskRecord], said: list[str]) -> list[str]:
    """Check what the robot said: some line, exactly one line, no line, the last report."""
    problems: list[str] = []
    for pattern in expect.said:
        if not any(re.search(pattern, line) for line in said):
            problems.append(f"the robot never said anything matching {pattern!r}")
    for pattern in expect.said_once:
        count = sum(1 for line in said if re.search(pattern, line))
        if count != 1:
            problems.append(f"the robot said {count} lines matching {pattern!r}, expected one")
    for pattern in expect.not_said:
        lines = [line for line in said if re.search(pattern, line)]
        if lines:
            problems.append(f"the robot said {lines[0]!r}, which matches {pattern!r}")
    last = next((t.outcome.reason for t in reversed(tasks) if t.outcome is not None), None)
    for pattern in expect.report:
        if last is None or not re.search(pattern, last):
            problems.append(f"the last task ended with {last!r}, nothing matching {pattern!r}")
    return problems


def _check_actions(expect: Expectations, actions: list[tuple[str, tuple[str, ...]]]) -> list[str]:
    problems = []
    position = 0
    for pattern in expect.actions:
        while position < len(actions) and not pattern.matches(*actions[position]):
            position += 1
        if position == len(actions):
            taken = ", ".join(f"{a}({','.join(args)})" for a, args in actions) or "none"
            problems.append(f"no {pattern} in order among the actions taken: {taken}")
            break
        position += 1
    for pattern in expect.no_actions:
        if any(pattern.matches(*a) for a in actions):
            problems.append(f"the robot did {pattern}, which it should not have")
    return problems


def _check_later_conflicts(expect: Expectations, conflicts: list[Conflict]) -> list[str]:
    """Each pattern must name a step that was found not to fit while still ahead."""
    ahead = [c.step for c in conflicts if c.later]
    problems = []
    for pattern in expect.later_conflicts:
        if not any(pattern.matches(step.action, step.args) for step in ahead):
            found = ", ".join(f"{s.action}({','.join(s.args)})" for s in ahead) or "none"
            problems.append(f"no conflict caught ahead on {pattern}; caught ahead: {found}")
    return problems


def _outcome_of(tasks: list[TaskRecord]) -> Outcome:
    last = next((t.outcome for t in reversed(tasks) if t.outcome is not None), None)
    return Outcome.NONE if last is None else outcome_for(last.status.value)


def _looks(kind: str, colour: str | None, size: str | None) -> str:
    return " ".join(w for w in (size, colour, kind) if w)
