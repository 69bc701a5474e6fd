"""The same knowledge and command give the same plan on every run (issue 13)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]

THREE_DELIVERIES = json.dumps([
    {"action": "give", "object": "apple", "goal": "mary",
     "modifiers": [{"attr": "number", "of": "apple", "value": 2}]},
    {"action": "bring", "object": "coke"},
    {"action": "give", "object": "beer", "goal": "james"},
])


def plan_with_hash_seed(seed: int) -> list[object]:
    env = dict(os.environ, PYTHONHASHSEED=str(seed), PYTHONPATH=str(REPO))
    done = subprocess.run(
        [sys.executable, "-m", "chatbot", "plan", "--frames", THREE_DELIVERIES],
        capture_output=True, text=True, env=env, check=True,
    )
    steps: list[object] = json.loads(done.stdout)["steps"]
    return steps


def test_a_plan_does_not_change_with_the_order_python_keeps_its_sets_in() -> None:
    plans = [plan_with_hash_seed(seed) for seed in (0, 1, 2)]
    assert plans[0]  # solved
    assert plans[1] == plans[0] and plans[2] == plans[0]
