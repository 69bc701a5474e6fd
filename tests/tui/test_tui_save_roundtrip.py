"""/save round-trips: chat sessions saved from the real backend replay to the same outcome.

Each session is driven the way the chat drives its backend (submit, /why, /stop), saved
with /save, then run by `semplan replay`'s code on a fresh house: every turn must get
the answer it got in the chat, and the task must end the same way.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
import yaml

from chatbot.backend import GREETING, SimBackend
from chatbot.replay import replay
from chatbot.session import (
    RerunMode,
    RerunTarget,
    RobotSaid,
    SessionEvent,
    StepState,
    TaskEnded,
)

WAIT_S = 120.0


class Chat:
    """A SimBackend driven as the app drives it, with what it said kept."""

    def __init__(self, tmp_path: Path) -> None:
        self.backend = SimBackend(
            world_path=None,
            kb_path=tmp_path / "kb.sqlite",
            rerun=RerunTarget(RerunMode.OFF),
            sim_output=tmp_path / "sim.log",
        )
        self.said: list[str] = []
        self.ended = 0
        self._news = threading.Condition()
        self.backend.start(self._emit)
        self.wait_for(lambda: any(GREETING in line for line in self.said))

    def _emit(self, event: SessionEvent) -> None:
        with self._news:
            if isinstance(event, RobotSaid | TaskEnded):
                self.said.append(event.text)
            if isinstance(event, TaskEnded):
                self.ended += 1
            self._news.notify_all()

    def wait_for(self, condition: Callable[[], bool]) -> None:
        with self._news:
            assert self._news.wait_for(condition, WAIT_S), f"never got there: {self.said}"

    def say(self, text: str) -> None:
        heard = len(self.said)
        self.backend.submit(text)
        self.wait_for(lambda: len(self.said) > heard)

    def after_steps(self, count: int) -> None:
        session = self.backend._session
        assert session is not None and session.wait_steps(count, WAIT_S)

    def task_ended(self, count: int = 1) -> None:
        self.wait_for(lambda: self.ended >= count)

    def save(self, path: Path) -> dict[str, object]:
        heard = len(self.said)
        self.backend.save_transcript(path)
        self.wait_for(lambda: any("saved" in s for s in self.said[heard:]))
        document: dict[str, object] = yaml.safe_load(path.read_text())
        return document


@pytest.fixture
def chat(tmp_path: Path) -> Iterator[Chat]:
    chat = Chat(tmp_path)
    yield chat
    chat.backend.shutdown(10.0)


def replays_the_same(chat: Chat, path: Path) -> None:
    parser = chat.backend._parser
    result = replay(path, parser)
    assert result.passed, f"{path.read_text()}\n{result.failures}"


def test_a_why_and_a_stop_mid_task_replay_to_the_same_stop(chat: Chat, tmp_path: Path) -> None:
    chat.say("bring me a beer from the cupboard")
    chat.after_steps(1)
    heard = len(chat.said)
    chat.backend.explain()
    chat.wait_for(lambda: len(chat.said) > heard)
    chat.backend.stop_task()
    chat.task_ended()
    saved = chat.save(tmp_path / "stopped.yaml")
    turns = saved["turns"]
    assert isinstance(turns, list)
    assert [t["user"] for t in turns] == ["bring me a beer from the cupboard", "why?", "stop"]
    assert saved["expect"] == {"outcome": "stopped"}
    replays_the_same(chat, tmp_path / "stopped.yaml")


def test_an_answered_question_and_a_change_of_mind_replay_the_same(
    chat: Chat, tmp_path: Path
) -> None:
    chat.say("bring me the cup from the table")
    assert any("which table" in s.lower() for s in chat.said)
    chat.say("the dining table")
    chat.after_steps(1)
    chat.say("no, go to the bedroom instead")
    chat.task_ended(2)
    saved = chat.save(tmp_path / "changed.yaml")
    assert len(saved["turns"]) == 3  # type: ignore[arg-type]
    replays_the_same(chat, tmp_path / "changed.yaml")


def test_a_why_asked_as_the_first_step_begins_replays_to_the_same_answer(
    chat: Chat, tmp_path: Path
) -> None:
    chat.say("go to the bedroom then the kitchen then come back to me")
    session = chat.backend._session
    assert session is not None
    deadline = time.monotonic() + WAIT_S
    while not any(row.status is StepState.RUNNING for row in session.views.rows):
        assert time.monotonic() < deadline, "no step began"
        time.sleep(0.01)
    heard = len(chat.said)
    chat.backend.explain()
    chat.wait_for(lambda: len(chat.said) > heard)
    assert chat.said[heard].startswith("I am about to")  # asked of a step, not the planner
    chat.task_ended()
    saved = chat.save(tmp_path / "why_at_once.yaml")
    assert saved["turns"][1]["after_steps"] == 0  # type: ignore[index]
    # replayed at once, the why reached the planner still at work: "not doing anything"
    replays_the_same(chat, tmp_path / "why_at_once.yaml")
