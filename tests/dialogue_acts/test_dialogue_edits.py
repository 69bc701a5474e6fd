"""The dialogue takes corrections, additions, interruptions and small talk about the task."""

from __future__ import annotations

import pytest

from asp.planner import Planner
from chatbot.dialogue import Dialogue, Reply, ReplyKind
from chatbot.nlu.conllu import parse_from_conllu
from chatbot.nlu.parse import Parse
from kb.frames import SPEAKER, Attr, Frame
from kb.store import KnowledgeBase
from kb.world import load_world

PARSES = {
    "give Mary a coke": """
1 give give VERB VB _ 0 root
2 Mary Mary PROPN NNP _ 1 iobj
3 a a DET DT _ 4 det
4 coke coke NOUN NN _ 1 obj
""",
    "bring me two apples": """
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 two two NUM CD _ 4 nummod
4 apples apple NOUN NNS _ 1 obj
""",
    "bring me a beer": """
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 a a DET DT _ 4 det
4 beer beer NOUN NN _ 1 obj
""",
    "give it to him": """
1 give give VERB VB _ 0 root
2 it it PRON PRP _ 1 obj
3 to to ADP IN _ 4 case
4 him he PRON PRP _ 1 obl
""",
    "give him a coke": """
1 give give VERB VB _ 0 root
2 him he PRON PRP _ 1 iobj
3 a a DET DT _ 4 det
4 coke coke NOUN NN _ 1 obj
""",
    "put the cup on the desk": """
1 put put VERB VB _ 0 root
2 the the DET DT _ 3 det
3 cup cup NOUN NN _ 1 obj
4 on on ADP IN _ 6 case
5 the the DET DT _ 6 det
6 desk desk NOUN NN _ 1 obl
""",
}


class TableParser:
    """Parses only the commands above: a fragment must never need the parser."""

    def parse(self, text: str) -> Parse:
        return parse_from_conllu(PARSES[text], text)


@pytest.fixture
def dialogue() -> Dialogue:
    return Dialogue(KnowledgeBase.from_world(load_world(None)), TableParser(),
                    Planner(time_limit_s=20))


def _say(dialogue: Dialogue, *lines: str) -> Reply:
    replies = [dialogue.handle(line) for line in lines]
    return replies[-1]


def _count(frame: Frame) -> int:
    return next((int(m.value) for m in frame.modifiers if m.attr is Attr.NUMBER), 1)


def test_not_one_person_but_another_replans_for_the_other(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "give Mary a coke", "No, not Mary, James.")
    assert reply.kind is ReplyKind.PLAN and [f.goal for f in reply.frames] == ["james"]


def test_a_person_too_adds_a_task_for_them(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "give Mary a coke", "Alex too")
    assert reply.kind is ReplyKind.PLAN
    assert [(f.object, f.goal) for f in reply.frames] == [("coke", "mary"), ("coke", "alex")]


def test_actually_a_number_changes_the_count(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "bring me two apples", "actually three")
    assert reply.kind is ReplyKind.PLAN and _count(reply.frames[0]) == 3


def test_stop_with_a_command_replaces_the_task_and_asks_to_stop(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "give Mary a coke", "Stop, bring me a beer instead")
    assert reply.kind is ReplyKind.PLAN and dialogue.stop_asked
    assert [(f.object, f.goal) for f in reply.frames] == [("beer", SPEAKER)]
    assert reply.text.startswith("OK, I'll stop.")


def test_wait_cancel_that_cancels(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "give Mary a coke", "wait, cancel that")
    assert reply.kind is ReplyKind.CANCELLED and dialogue.last_frames == ()


def test_carry_on_after_a_stop_plans_the_stopped_task_again(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "give Mary a coke", "stop", "ok carry on")
    assert reply.kind is ReplyKind.PLAN and [f.goal for f in reply.frames] == ["mary"]


def test_thanks_is_acknowledged_and_keeps_the_task(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "give Mary a coke", "thanks")
    assert reply.kind is ReplyKind.ACK and reply.text == "You're welcome."
    assert [f.goal for f in dialogue.last_frames] == ["mary"]


def test_the_person_a_correction_names_is_a_referent(dialogue: Dialogue) -> None:
    _say(dialogue, "give Mary a coke", "No, not Mary, James.")
    assert dialogue.discourse.mentions[-1].name == "james"


def test_a_fragment_then_a_command_gives_the_command_its_referents(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "give Mary a coke", "James is better, give it to him")
    assert reply.kind is ReplyKind.PLAN
    assert [(f.object, f.goal) for f in reply.frames] == [("coke", "james")]


def test_a_person_then_is_the_person_instead(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "give Mary a coke", "ok, James then")
    assert reply.kind is ReplyKind.PLAN and [f.goal for f in reply.frames] == ["james"]


def test_yes_thanks_to_a_confirmation_is_a_yes() -> None:
    confirming = Dialogue(KnowledgeBase.from_world(load_world(None)), TableParser(),
                          Planner(time_limit_s=20), confirm=True)
    assert _say(confirming, "give Mary a coke").kind is ReplyKind.QUESTION
    assert _say(confirming, "yes thanks").kind is ReplyKind.PLAN


def test_a_remark_on_a_person_gives_the_command_its_him(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "James looks hungry, give him a coke")
    assert reply.kind is ReplyKind.PLAN and [f.goal for f in reply.frames] == ["james"]


def test_no_and_a_place_moves_the_goal_even_while_searching(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "put the cup on the desk", "no, on the bed")
    assert reply.kind is ReplyKind.PLAN and [f.goal for f in reply.frames] == ["bed"]


def test_no_and_a_place_for_a_task_with_no_place_is_where_to_look(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "give Mary a coke", "no, in the cupboard")
    assert reply.kind is ReplyKind.ACK and [f.goal for f in reply.frames] == ["mary"]
