"""Transcripts: recorded dialogues with the world, scripted events and what must hold.

A transcript (YAML) names a world, the scripted changes and faults the simulator plays,
the turns (what the user says and patterns the robot's replies must match) and the
expectations checked at the end against the simulated truth and the robot's actions.
`semplan replay` runs them on the real stack; the chat's `/save` writes them.

    name: scenario 1, vague information
    world: default                 # or a path relative to this file
    before: [other.yaml]           # run first, in the same KB (knowledge carries over)
    events:                        # the simulator's script format (sim/script.py)
      - {when: {arrive: cupboard}, do: remove, object: coke1}
    turns:
      - user: bring me a coke
        robot: "(?i)where should I look"     # one pattern or a list; each must match
      - user: in the kitchen                  # a reply of this turn (re.search)
        robot: ["(?i)coke"]
      - user: stop                            # `after_steps: N` sends the line while the
        after_steps: 2                        # task runs, once N steps have finished
    expect:
      held: [{by: jamie, type: coke}]         # also count: N, colour: red, size: big
      placed: [{type: cup, on: dining_table}] # the same keys
      robot: {room: study}                    # and/or near: desk, and/or holding: [book]
                                              # (what it really holds; [] for nothing)
      actions: ["findObj(_, kitchen_table)", "findObj(_, cupboard)"]   # in this order
      no_actions: ["pickup(_, living_table, _)"]
      searched: [kitchen_table, cupboard]     # places searched, in this order
      later_conflicts: ["pickup(_, kitchen_table, _)"]   # steps found not to fit while
                                              # other steps still came before them
      said: ["(?i)could not"]                 # some robot line, anywhere
      said_once: ["(?i)simulator stopped"]    # exactly one robot line
      not_said: ["(?i)closed"]                # no robot line
      report: ["(?i)I looked at the sofa"]    # the last task's closing words
      outcome: reached                        # reached | failed | stopped | none

The truth checks (held, placed, robot) need a live simulator: after a scripted
kill_sim, freeze_sim or hang_sim a transcript checks words and actions only.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from enum import StrEnum
from pathlib import Path
from typing import Any

from yaml.nodes import Node, SequenceNode

from kb.safeload import read_document
from kb.worldspec import WorldError
from kb.yamlnodes import Mapping_, Reader, plain_value

TOP_KEYS = frozenset(
    {"name", "description", "world", "speaker", "before", "events", "turns", "expect"}
)
TURN_KEYS = frozenset({"user", "robot", "after_steps", "note"})
EXPECT_KEYS = frozenset(
    {"held", "placed", "robot", "actions", "no_actions", "later_conflicts", "searched", "said",
     "said_once", "not_said", "report", "outcome"}
)
MAX_TURN_CHARS = 5000


class TranscriptError(ValueError):
    """A transcript that cannot be used; the message names the file and the line."""


class Outcome(StrEnum):
    """How the last task of a transcript must end."""

    REACHED = "reached"
    """The goal was reached."""
    FAILED = "failed"
    """The robot gave up and said why."""
    STOPPED = "stopped"
    """The user stopped the task."""
    NONE = "none"
    """No task ran (questions only, or a request the robot refused)."""


def outcome_for(status: str) -> Outcome:
    """Return the transcript outcome for an executive outcome status (reached, ...)."""
    if status == "reached":
        return Outcome.REACHED
    if status == "stopped":
        return Outcome.STOPPED
    if status == "rejected":
        return Outcome.NONE
    return Outcome.FAILED


@dataclass(frozen=True)
class Turn:
    user: str
    robot: tuple[str, ...]
    """Regular expressions; each must match one of the robot's lines for this turn."""
    line: int
    after_steps: int | None = None
    """Send while the task runs, once this many steps are done (None: when it is idle)."""


@dataclass(frozen=True)
class Held:
    by: str
    type: str
    count: int = 1
    colour: str | None = None
    size: str | None = None
    """Only things of this colour (size) count; None: any."""


@dataclass(frozen=True)
class Placed:
    type: str
    on: str
    count: int = 1
    colour: str | None = None
    size: str | None = None


@dataclass(frozen=True)
class ActionPattern:
    """action(arg, ...) where an argument `_` matches anything."""

    action: str
    args: tuple[str, ...]

    def matches(self, action: str, args: tuple[str, ...]) -> bool:
        return (
            action == self.action
            and len(args) == len(self.args)
            and all(p in ("_", a) for p, a in zip(self.args, args, strict=True))
        )

    def __str__(self) -> str:
        return f"{self.action}({', '.join(self.args)})"


@dataclass(frozen=True)
class Expectations:
    held: tuple[Held, ...] = ()
    placed: tuple[Placed, ...] = ()
    robot_room: str | None = None
    robot_near: str | None = None
    robot_holding: tuple[str, ...] | None = None
    """Types the robot really holds at the end, one per thing (None: not checked)."""
    actions: tuple[ActionPattern, ...] = ()
    no_actions: tuple[ActionPattern, ...] = ()
    later_conflicts: tuple[ActionPattern, ...] = ()
    searched: tuple[str, ...] | None = None
    said: tuple[str, ...] = ()
    said_once: tuple[str, ...] = ()
    not_said: tuple[str, ...] = ()
    report: tuple[str, ...] = ()
    """Patterns the closing words of the last task must each match."""
    outcome: Outcome | None = None
    line: int = 0

    @property
    def needs_truth(self) -> bool:
        """Return True if a check reads the simulator's ground truth."""
        robot = (self.robot_room, self.robot_near, self.robot_holding)
        return bool(self.held or self.placed or any(r is not None for r in robot))


@dataclass(frozen=True)
class Transcript:
    name: str
    path: Path
    world: Path | None
    """None: the default house."""
    speaker: str | None
    before: tuple[Path, ...]
    events: tuple[dict[str, Any], ...]
    events_line: int
    turns: tuple[Turn, ...]
    expect: Expectations


ACTION_PATTERN = re.compile(r"^\s*([A-Za-z]\w*)\s*\(([^()]*)\)\s*$")


def load_transcript(path: str | Path) -> Transcript:
    """Return the transcript in a YAML file; TranscriptError names file and line."""
    path = Path(path)
    try:
        return _parse(read_document(path), path)
    except WorldError as error:
        raise TranscriptError(str(error)) from None


def _parse(text: str, path: Path) -> Transcript:
    reader = Reader(str(path))
    root = reader.compose(text)
    if root is None:
        raise reader.error(None, "the transcript is empty")
    top = reader.mapping(root, "the transcript", TOP_KEYS)
    turns = tuple(_turn(reader, node) for node in top.items("turns"))
    if not turns:
        raise top.error("a transcript needs at least one turn under 'turns'")
    world_text = top.optional_text("world")
    world = None if world_text in (None, "default") else (path.parent / str(world_text))
    events_node = top.node_of("events")
    events = _plain_list(reader, events_node, "events") if events_node is not None else ()
    return Transcript(
        name=top.optional_text("name") or path.stem,
        path=path,
        world=world,
        speaker=top.optional_ident("speaker"),
        before=tuple(
            path.parent / reader.text(node, "an entry of 'before'") for node in top.items("before")
        ),
        events=events,
        events_line=0 if events_node is None else events_node.start_mark.line + 1,
        turns=turns,
        expect=_expectations(reader, top.optional_section("expect", EXPECT_KEYS)),
    )


def _turn(reader: Reader, node: Node) -> Turn:
    turn = reader.mapping(node, "a turn", TURN_KEYS)
    user = reader.text(turn.require("user"), "user of a turn")
    if len(user) > MAX_TURN_CHARS:
        raise turn.error(f"a turn is limited to {MAX_TURN_CHARS} characters", "user")
    after = turn.node_of("after_steps")
    return Turn(
        user=user,
        robot=_patterns(reader, turn, "robot"),
        line=turn.line,
        after_steps=None if after is None else reader.integer(after, "after_steps"),
    )


def _patterns(reader: Reader, mapping: Mapping_, key: str) -> tuple[str, ...]:
    node = mapping.node_of(key)
    if node is None:
        return ()
    items = reader.sequence(node, key) if isinstance(node, SequenceNode) else (node,)
    patterns = tuple(reader.text(item, f"a pattern in {key!r}") for item in items)
    for item, pattern in zip(items, patterns, strict=True):
        try:
            re.compile(pattern)
        except re.error as error:
            raise reader.error(item, f"{pattern!r} is not a regular expression: {error}") from None
    return patterns


def _expectations(reader: Reader, expect: Mapping_ | None) -> Expectations:
    if expect is None:
        return Expectations()
    robot = expect.optional_section("robot", frozenset({"room", "near", "holding"}))
    outcome_text = expect.optional_text("outcome")
    try:
        outcome = None if outcome_text is None else Outcome(outcome_text)
    except ValueError:
        known = ", ".join(o.value for o in Outcome)
        raise expect.error(f"outcome must be one of {known}", "outcome") from None
    searched_node = expect.node_of("searched")
    return Expectations(
        held=tuple(_held(reader, n) for n in expect.items("held")),
        placed=tuple(_placed(reader, n) for n in expect.items("placed")),
        robot_room=None if robot is None else robot.optional_ident("room"),
        robot_near=None if robot is None else robot.optional_ident("near"),
        robot_holding=None if robot is None else _holding(reader, robot),
        actions=tuple(_action(reader, n) for n in expect.items("actions")),
        no_actions=tuple(_action(reader, n) for n in expect.items("no_actions")),
        later_conflicts=tuple(_action(reader, n) for n in expect.items("later_conflicts")),
        searched=None
        if searched_node is None
        else tuple(reader.ident(n, "a searched place") for n in expect.items("searched")),
        said=_patterns(reader, expect, "said"),
        said_once=_patterns(reader, expect, "said_once"),
        not_said=_patterns(reader, expect, "not_said"),
        report=_patterns(reader, expect, "report"),
        outcome=outcome,
        line=expect.line,
    )


def _holding(reader: Reader, robot: Mapping_) -> tuple[str, ...] | None:
    node = robot.node_of("holding")
    if node is None:
        return None
    return tuple(reader.ident(n, "a type the robot holds") for n in robot.items("holding"))


_LOOKS = frozenset({"colour", "size"})


def _held(reader: Reader, node: Node) -> Held:
    held = reader.mapping(node, "a 'held' expectation", frozenset({"by", "type", "count"}) | _LOOKS)
    return Held(
        held.ident("by"),
        held.ident("type"),
        _count(held),
        held.optional_ident("colour"),
        held.optional_ident("size"),
    )


def _placed(reader: Reader, node: Node) -> Placed:
    keys = frozenset({"type", "on", "count"}) | _LOOKS
    placed = reader.mapping(node, "a 'placed' expectation", keys)
    return Placed(
        placed.ident("type"),
        placed.ident("on"),
        _count(placed),
        placed.optional_ident("colour"),
        placed.optional_ident("size"),
    )


def _count(mapping: Mapping_) -> int:
    count = mapping.integer("count", 1)
    if not 0 <= count <= 100:
        raise mapping.error("count must be from 0 to 100", "count")
    return count


def _action(reader: Reader, node: Node) -> ActionPattern:
    text = reader.text(node, "an action pattern")
    match = ACTION_PATTERN.match(text)
    if match is None:
        raise reader.error(node, f"{text!r} is not an action pattern like moveTo(_, kitchen)")
    args = tuple(a.strip() for a in match.group(2).split(",")) if match.group(2).strip() else ()
    return ActionPattern(match.group(1), args)


def _plain_list(reader: Reader, node: Node, what: str) -> tuple[dict[str, Any], ...]:
    """Return a list of mappings as plain Python values (the sim validates them)."""
    items = reader.sequence(node, what)
    plain = []
    for item in items:
        value = plain_value(item, reader.source)
        if not isinstance(value, dict):
            raise reader.error(item, f"each entry of {what!r} must be a mapping")
        plain.append(value)
    return tuple(plain)

