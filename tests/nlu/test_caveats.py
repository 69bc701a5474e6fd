"""Qualities the robot cannot judge are said, not silently dropped."""

from __future__ import annotations

from nlu_helpers import understand

from asp.planner import Planner
from chatbot.dialogue import Dialogue, ReplyKind
from chatbot.nlu.conllu import parse_from_conllu
from chatbot.nlu.parse import Parse
from kb.store import KnowledgeBase
from kb.world import load_world

HEAVIEST_CUP = """
1 give give VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 the the DET DT _ 5 det
4 heaviest heavy ADJ JJS _ 5 amod
5 cup cup NOUN NN _ 1 obj
"""
RED_CUP = HEAVIEST_CUP.replace("heaviest heavy ADJ JJS", "red red ADJ JJ")
OTHER_CUP = HEAVIEST_CUP.replace("heaviest heavy ADJ JJS", "other other ADJ JJ")


class OneParse:
    def __init__(self, conllu: str) -> None:
        self.conllu = conllu

    def parse(self, text: str) -> Parse:
        return parse_from_conllu(self.conllu, text)


def test_an_adjective_that_is_no_colour_or_size_is_kept_as_unjudged() -> None:
    result = understand(HEAVIEST_CUP)
    assert result.frames and result.unjudged == ("heaviest",)


def test_colours_and_words_like_other_are_judged() -> None:
    assert understand(RED_CUP).unjudged == ()
    assert understand(OTHER_CUP).unjudged == ()


def test_the_plan_reply_says_what_the_robot_cannot_judge() -> None:
    kb = KnowledgeBase.from_world(load_world(None))
    dialogue = Dialogue(kb, OneParse(HEAVIEST_CUP), Planner())
    reply = dialogue.handle("give me the heaviest cup")  # no cup known: searched for at once
    assert reply.kind is ReplyKind.PLAN
    assert "I can't tell what is 'heaviest'" in reply.text
