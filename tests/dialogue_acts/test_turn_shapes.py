"""Whole turns whose shape decides the reply: confirmations keep the task, stops before a
command, remarks beside a command, statements with verbs and places no list had."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from asp.planner import Planner
from chatbot.dialogue import Dialogue, Reply, ReplyKind
from chatbot.nlu.understand import Parser
from kb.facts import Pred
from kb.store import KnowledgeBase
from kb.world import load_world


@pytest.fixture
def kb() -> Iterator[KnowledgeBase]:
    with KnowledgeBase.from_world(load_world(None)) as store:
        yield store


@pytest.fixture
def dialogue(kb: KnowledgeBase, parser: Parser) -> Dialogue:
    return Dialogue(kb, parser, Planner(time_limit_s=20))


def _say(dialogue: Dialogue, *lines: str) -> Reply:
    return [dialogue.handle(line) for line in lines][-1]


def _things(reply: Reply) -> list[str | None]:
    return sorted(str(f.object) for f in reply.frames)


def test_agreeing_with_the_task_as_it_stands_changes_nothing(dialogue: Dialogue) -> None:
    planned = _say(dialogue, "bring me a coke and an apple", "scrap the apple")
    reply = dialogue.handle("yeah just the coke")
    assert reply.kind is ReplyKind.ACK and reply.frames == planned.frames


def test_agreeing_with_the_order_adds_nothing_twice(dialogue: Dialogue) -> None:
    planned = _say(
        dialogue, "Bring me a coke, then give James an apple.", "no wait, do James first"
    )
    reply = dialogue.handle("yes, James first, then me")
    assert reply.kind is ReplyKind.ACK and _things(reply) == _things(planned)


def test_a_yes_naming_something_new_is_no_agreement(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "bring me a coke", "yes and an apple")
    assert reply.kind is ReplyKind.PLAN and _things(reply) == ["apple", "coke"]


def test_cancel_that_and_a_command_runs_the_command(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "Go find Alex.", "Cancel that and go to the kitchen.")
    assert reply.kind is ReplyKind.PLAN and [f.goal for f in reply.frames] == ["kitchen"]


def test_a_stop_before_a_remark_cancels_the_task(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "Could you put the remote on the couch?",
                 "Actually don't bother, I found it.")
    assert reply.kind is ReplyKind.CANCELLED


def test_never_mind_with_no_task_is_only_a_remark(dialogue: Dialogue) -> None:
    assert dialogue.handle("never mind, it doesn't matter").kind is ReplyKind.ACK


def test_a_remark_before_a_hint_leaves_the_hint(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "Find the remote.", "I think Mary was watching TV, so try the lounge.")
    assert reply.kind is ReplyKind.ACK and "living room" in reply.text


def test_a_remark_names_who_a_command_is_for(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "James looks exhausted, poor guy. Get him a beer.")
    assert reply.kind is ReplyKind.PLAN and reply.frames[0].goal == "james"


def test_a_thing_of_a_new_kind_the_speaker_left_somewhere_is_a_referent(
    dialogue: Dialogue,
) -> None:
    reply = _say(dialogue, "I left a pen on the nightstand.", "Could you put it on my desk?")
    assert reply.kind is ReplyKind.PLAN and reply.frames[0].goal == "desk"


def test_a_thing_said_after_a_place_shares_it(dialogue: Dialogue, kb: KnowledgeBase) -> None:
    reply = dialogue.handle("fyi theres a pepsi on top of the fridge, and some oranges")
    assert reply.kind is ReplyKind.ACK and "orange" in reply.text


def test_a_verb_no_list_has_still_places_the_thing(dialogue: Dialogue, kb: KnowledgeBase) -> None:
    assert dialogue.handle("the remote slid under the sofa").kind is ReplyKind.ACK
    told = kb.snapshot().assumed_facts()
    assert any(f.pred is Pred.IS_PLACED and f.args[1] == "sofa" for f in told)


def test_someone_there_with_a_known_person_is_there(dialogue: Dialogue, kb: KnowledgeBase) -> None:
    assert dialogue.handle("Peter's in the kitchen with James.").kind is ReplyKind.ACK
    reply = dialogue.handle("take Peter an apple")
    assert reply.kind is ReplyKind.PLAN


def test_a_relative_met_with_no_place_is_someone_to_serve(dialogue: Dialogue) -> None:
    assert dialogue.handle("My cousin Tom is coming over.").kind is ReplyKind.ACK
    assert dialogue.handle("Give him a beer.").frames[0].goal == "tom"


def test_his_room_for_a_thing_is_its_owners_room(dialogue: Dialogue, kb: KnowledgeBase) -> None:
    reply = _say(dialogue, "Bring me Alex's cup.", "it should be in his room")
    assert reply.kind is ReplyKind.ACK and "bedroom" in reply.text


def test_a_need_said_as_a_feeling_of_the_body_is_a_need(dialogue: Dialogue) -> None:
    reply = dialogue.handle("my throat is so dry")
    assert reply.kind is ReplyKind.PLAN and reply.frames[0].object == "drink"


def test_leaving_a_thing_where_it_is_is_no_task(dialogue: Dialogue) -> None:
    reply = dialogue.handle("bring the cup here and leave the bowl where it is")
    assert reply.kind is ReplyKind.PLAN and _things(reply) == ["cup"]


def test_a_where_question_asked_politely_is_a_find(dialogue: Dialogue) -> None:
    reply = dialogue.handle("could you tell me where the remote is")
    assert reply.kind is ReplyKind.PLAN and reply.frames[0].object is not None


def test_a_thing_then_please_asks_for_the_thing(dialogue: Dialogue) -> None:
    reply = dialogue.handle("a pepsi, please")
    assert reply.kind is ReplyKind.PLAN and reply.frames[0].goal == "speaker"


def test_a_cancel_with_no_task_cancels_nothing(dialogue: Dialogue) -> None:
    assert dialogue.handle("forget it").kind is ReplyKind.ACK


def test_a_subject_with_a_relative_clause_is_still_placed(
    dialogue: Dialogue, kb: KnowledgeBase
) -> None:
    assert dialogue.handle("the bowl you asked for is in the cupboard").kind is ReplyKind.ACK
    told = kb.snapshot().assumed_facts()
    assert any(f.pred is Pred.IS_PLACED and f.args[1] == "cupboard" for f in told)
