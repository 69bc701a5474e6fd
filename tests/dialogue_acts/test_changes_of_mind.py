"""A task called off and wanted again, and one part of a task said anew."""

from __future__ import annotations

from chatbot.dialogue import Dialogue
from kb.frames import Action


def test_do_take_it_after_a_cancel_resumes_the_task(dialogue: Dialogue) -> None:
    dialogue.handle("take the remote to the living room")
    dialogue.handle("whatever, don't bother")
    reply = dialogue.handle("actually no, do take it, Mary wants to watch telly")
    assert [(f.action, f.goal) for f in reply.frames] == [(Action.BRING, "living_room")]


def test_instead_with_another_thing_replaces_that_persons_part(dialogue: Dialogue) -> None:
    dialogue.handle("first go to the kitchen, then bring Mary an apple, then come back to me")
    reply = dialogue.handle("oh wait, Mary isn't hungry, bring her an orange instead")
    assert [(f.action, f.object) for f in reply.frames] == [
        (Action.MOVE, None), (Action.BRING, "orange"), (Action.MOVE, None)]


def test_while_you_are_there_is_no_place_to_ask_about(dialogue: Dialogue) -> None:
    dialogue.handle("bring me the blue book")
    reply = dialogue.handle("and bring Mary the red one since you're there")
    assert [(f.object, f.goal) for f in reply.frames][-1][1] == "mary"
