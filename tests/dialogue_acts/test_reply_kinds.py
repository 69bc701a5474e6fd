"""The kind of reply a turn gets, on turns written the way people type (issue 11).

Statements of where things and people are (with any verb), remarks and small talk,
needs, questions to the robot and commands, each in a fresh conversation on the
default house with the real parser and planner (no simulator). The turns were
written before the rules that read them (data/reply_kinds.jsonl); the earlier turns
of an item set the scene and are not judged.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from chatbot.dialogue import Dialogue
from chatbot.nlu.reply import ReplyKind

TURNS = [
    json.loads(line)
    for line in (Path(__file__).parent / "data" / "reply_kinds.jsonl").read_text().splitlines()
    if line.strip()
]


@pytest.mark.parametrize(
    "item", TURNS, ids=[f"{t['about']}: {' / '.join(t['turns'])}" for t in TURNS]
)
def test_a_turn_gets_the_kind_of_reply_a_person_expects(
    dialogue: Dialogue, item: dict[str, Any]
) -> None:
    for before in item["turns"][:-1]:
        dialogue.handle(before)
    reply = dialogue.handle(item["turns"][-1])
    assert reply.kind.value == item["kind"], reply.text


def test_a_wish_said_with_where_the_person_is_is_planned(dialogue: Dialogue) -> None:
    reply = dialogue.handle("James fancies an orange, he's at the counter")
    assert reply.kind is ReplyKind.PLAN
    assert [(f.object, f.goal) for f in reply.frames] == [("orange", "james")]
