"""The robot's first line says whom it is talking to."""

from __future__ import annotations

from chatbot.backend import GREETING, greeting_for


def test_the_greeting_names_the_speaker() -> None:
    assert greeting_for("Jamie") == f"Hi Jamie! {GREETING}"


def test_with_no_name_known_the_greeting_is_plain() -> None:
    assert greeting_for(None).startswith("Hello! ")
