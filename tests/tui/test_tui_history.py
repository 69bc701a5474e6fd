"""The input history: up and down like a shell."""

from __future__ import annotations

import pytest

from chatbot.tui.history import InputHistory


def history_of(*lines: str, limit: int = 200) -> InputHistory:
    history = InputHistory(limit)
    for line in lines:
        history.add(line)
    return history


def test_previous_walks_back_from_the_newest() -> None:
    history = history_of("a", "b")
    assert [history.previous(""), history.previous("")] == ["b", "a"]


def test_previous_stops_at_the_oldest() -> None:
    history = history_of("a")
    history.previous("")
    assert history.previous("") == "a"


def test_next_past_the_newest_brings_back_the_draft() -> None:
    history = history_of("a", "b")
    history.previous("half typed")
    assert history.next() == "half typed"


def test_previous_on_an_empty_history_keeps_the_line() -> None:
    assert InputHistory().previous("draft") == "draft"


def test_a_repeated_line_is_kept_once() -> None:
    assert history_of("a", "a").lines == ("a",)


def test_blank_lines_are_not_kept() -> None:
    assert history_of("a", "  ").lines == ("a",)


def test_the_oldest_lines_go_past_the_limit() -> None:
    assert history_of("a", "b", "c", limit=2).lines == ("b", "c")


def test_adding_a_line_ends_browsing() -> None:
    history = history_of("a", "b")
    history.previous("")
    history.previous("")
    history.add("c")
    assert history.previous("") == "c"


def test_the_limit_must_be_positive() -> None:
    with pytest.raises(ValueError):
        InputHistory(0)
