"""`semplan dialogue --jsonl`: a conversation a line, its replies and final task."""

from __future__ import annotations

import json

import pytest

from chatbot.commands.dialogue import conversation_line
from chatbot.nlu.pipeline import load_parser
from chatbot.nlu.understand import Parser
from kb.world import WorldSpec, load_world


@pytest.fixture(scope="module")
def parser() -> Parser:
    return load_parser()


@pytest.fixture(scope="module")
def world() -> WorldSpec:
    return load_world(None)


def test_each_turn_gets_its_reply_kind_and_the_plan_is_the_task(
    parser: Parser, world: WorldSpec
) -> None:
    answer = conversation_line(json.dumps(["bring me the blue book"]), 1, world, parser)
    [turn] = answer["turns"]
    assert turn["kind"] == "plan"
    assert turn["frames"][0]["action"] == "bring"
    [condition] = answer["task"]["goal"]["conditions"]
    assert (condition["pred"], condition["target"]) == ("isHeld", "jamie")
    thing = condition["thing"]
    assert (thing["type"], thing["qualities"]) == ("book", {"colour": "blue"})


def test_a_cancel_leaves_no_task(parser: Parser, world: WorldSpec) -> None:
    answer = conversation_line(json.dumps(["bring me the blue book", "stop"]), 1, world, parser)
    assert [t["kind"] for t in answer["turns"]] == ["plan", "cancelled"]
    assert answer["task"] is None


def test_a_line_that_is_no_list_of_turns_gets_its_reason(parser: Parser, world: WorldSpec) -> None:
    answer = conversation_line('{"turns": 3}', 7, world, parser)
    assert "a conversation is a JSON array of strings" in answer["error"]
    assert answer["turns"] == [] and answer["task"] is None
