"""The bridge from the backend thread to the app: batched, ordered, thread-safe."""

from __future__ import annotations

import threading

import pytest
from textual.message import Message

from chatbot.session import (
    BackendError,
    Busy,
    KnowledgeShown,
    PlanShown,
    RobotSaid,
    RobotStatus,
    StepState,
    StepStateChanged,
    StepView,
    TaskEnded,
)
from chatbot.tui.bridge import EventBridge, coalesce
from chatbot.tui.messages import SessionEventsWaiting


class Target:
    """Stands in for the app: records what is posted, or refuses like a closing app."""

    def __init__(self, accepts: bool = True) -> None:
        self.accepts = accepts
        self.posted: list[Message] = []

    def post_message(self, message: Message) -> bool:
        self.posted.append(message)
        return self.accepts


def test_a_burst_of_events_posts_one_message() -> None:
    target = Target()
    bridge = EventBridge(target)  # type: ignore[arg-type]
    bridge.emit(RobotStatus("study"))
    bridge.emit(RobotStatus("kitchen"))
    assert len(target.posted) == 1
    assert isinstance(target.posted[0], SessionEventsWaiting)


def test_take_returns_the_events_in_the_order_emitted() -> None:
    bridge = EventBridge(Target())  # type: ignore[arg-type]
    bridge.emit(RobotSaid("one"))
    bridge.emit(RobotSaid("two"))
    assert bridge.take() == (RobotSaid("one"), RobotSaid("two"))
    assert bridge.take() == ()


def test_the_next_event_after_a_take_posts_again() -> None:
    target = Target()
    bridge = EventBridge(target)  # type: ignore[arg-type]
    bridge.emit(RobotSaid("one"))
    bridge.take()
    bridge.emit(RobotSaid("two"))
    assert len(target.posted) == 2


def test_anything_but_a_session_event_is_refused() -> None:
    bridge = EventBridge(Target())  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="SessionEvent"):
        bridge.emit("hello")  # type: ignore[arg-type]


def test_events_for_a_closing_app_are_dropped() -> None:
    bridge = EventBridge(Target(accepts=False))  # type: ignore[arg-type]
    bridge.emit(RobotSaid("too late"))
    assert bridge.take() == ()


def test_events_from_many_threads_all_arrive() -> None:
    bridge = EventBridge(Target())  # type: ignore[arg-type]

    def send(n: int) -> None:
        for i in range(200):
            bridge.emit(RobotStatus(f"room{n}_{i}"))

    threads = [threading.Thread(target=send, args=(n,)) for n in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    events = bridge.take()
    assert len(events) == 800
    places = [e.place for e in events if isinstance(e, RobotStatus) and e.place.startswith("room0")]
    assert places == [f"room0_{i}" for i in range(200)]


def test_coalescing_keeps_every_conversation_line_in_order() -> None:
    burst = (RobotSaid("one"), BackendError("two"), TaskEnded(True, "three"), RobotSaid("four"))
    assert coalesce(burst) == burst


def test_coalescing_keeps_only_the_last_robot_status() -> None:
    burst = (RobotStatus("study"), RobotSaid("hi"), RobotStatus("kitchen"))
    assert coalesce(burst) == (RobotSaid("hi"), RobotStatus("kitchen"))


def test_coalescing_keeps_the_last_state_of_each_step() -> None:
    burst = (
        StepStateChanged(0, StepState.RUNNING),
        StepStateChanged(1, StepState.RUNNING),
        StepStateChanged(0, StepState.DONE),
    )
    assert coalesce(burst) == burst[1:]


def test_coalescing_drops_plans_and_step_states_a_later_plan_replaces() -> None:
    first, second = PlanShown((StepView(0, "a"),)), PlanShown((StepView(0, "b"),))
    burst = (
        first,
        StepStateChanged(0, StepState.DONE),
        second,
        StepStateChanged(0, StepState.RUNNING),
    )
    assert coalesce(burst) == burst[2:]


def test_coalescing_keeps_only_the_last_knowledge() -> None:
    old, new = KnowledgeShown(("a",), ()), KnowledgeShown(("b",), ())
    assert coalesce((old, Busy(True, "x"), new)) == (Busy(True, "x"), new)
