"""One thing sent to two places or people is read once, to the first, while the robot
asks which (conflicts.two_goals)."""

from __future__ import annotations

from chatbot.nlu.understand import Understander


def test_one_thing_to_two_people_is_one_frame_and_a_question(understander: Understander) -> None:
    result = understander.understand("give the cup to Mary and James")
    assert result.clarify is not None
    assert [(f.object, f.goal) for f in result.frames] == [("cup", "mary")]
