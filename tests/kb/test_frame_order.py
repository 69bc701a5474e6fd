"""A frame said after the others ("then") keeps that through JSON."""

from __future__ import annotations

from kb.frames import Action, Frame


def test_then_survives_a_json_round_trip() -> None:
    frame = Frame(Action.BRING, object="coke", then=True)
    assert Frame.from_json(frame.to_json()) == frame


def test_a_frame_without_then_writes_no_then() -> None:
    assert "then" not in Frame(Action.BRING, object="coke").to_json()
