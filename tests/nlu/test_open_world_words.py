"""Names, kinds and places the robot did not know, read with the real pipeline."""

from __future__ import annotations

from nlu_helpers import frames_of, mods, read

from asp.planner import Planner
from chatbot.dialogue import Dialogue
from chatbot.nlu.pipeline import load_parser
from chatbot.nlu.reply import ReplyKind
from chatbot.nlu.understand import Understander
from kb.store import KnowledgeBase
from kb.world import load_world


def test_a_stranger_said_to_be_somewhere_is_a_person_to_look_for_there(
    understander: Understander,
) -> None:
    result = read(understander, "Bring an apple to Priya in the kitchen")
    assert result.clarify is None and result.strangers == ("priya",)
    assert [f.action.value for f in result.frames] == ["find", "bring"]


def test_a_stranger_said_nowhere_is_asked_about(understander: Understander) -> None:
    result = read(understander, "Bring an apple to Priya")
    assert result.clarify is not None and result.clarify.question == "Who is Priya?"


def test_where_a_served_person_is_becomes_a_find_there_first(
    understander: Understander,
) -> None:
    got = frames_of(understander, "Bring a coke to Mary in the dining room.")
    assert got == [("find", "mary", "dining_room", None), ("bring", "coke", None, "mary")]


def test_going_to_a_person_in_a_room_is_finding_them_there(
    understander: Understander,
) -> None:
    assert frames_of(understander, "Go to Mary in the bedroom.") == [
        ("find", "mary", "bedroom", None)
    ]


def test_a_noun_the_robot_never_heard_of_is_a_new_kind_to_fetch(
    understander: Understander,
) -> None:
    result = read(understander, "Bring me a towel.")
    assert result.error is None and result.new_kinds == ("towel",)


def test_a_need_of_rest_or_care_is_no_kind_to_fetch_nor_a_slip(
    understander: Understander,
) -> None:
    result = read(understander, "I could use a hug")
    assert result.error is not None and "nothing I can fetch" in result.error
    assert result.new_kinds == () and result.corrections == ()


def test_what_is_said_of_a_bottle_is_said_of_the_water_in_it(
    understander: Understander,
) -> None:
    result = read(understander, "Bring me a big bottle of water.")
    assert ("size", "water", "big") in mods(result.frames[0])


def test_in_the_chat_a_stranger_becomes_a_person_of_the_kb_and_a_new_kind_a_kind() -> None:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        dialogue = Dialogue(kb, load_parser(), Planner())
        assert dialogue.handle("find Priya in the kitchen").kind is ReplyKind.PLAN
        assert dialogue.handle("bring me a towel").kind is ReplyKind.PLAN
        assert kb.snapshot().is_a("priya", "human") and "towel" in kb.types


def test_a_short_word_one_slip_from_one_kind_of_thing_is_that_thing(
    understander: Understander,
) -> None:
    result = read(understander, "give james a ber")
    assert result.corrections == (("ber", "beer"),) and result.frames[0].object == "beer"


def test_a_person_found_after_going_somewhere_is_looked_for_there(
    understander: Understander,
) -> None:
    result = read(understander, "Go to the guest bedroom, find Lisa and bring her a book.")
    finds = [f for f in result.frames if f.action.value == "find"]
    assert result.clarify is None and finds and finds[0].source == "guest_bedroom"


def test_a_thing_told_of_a_kind_never_heard_of_is_learnt_with_its_place() -> None:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        dialogue = Dialogue(kb, load_parser(), Planner())
        assert dialogue.handle("Two towels are on the nightstand.").kind is ReplyKind.ACK
        towels = kb.snapshot().of_type("towel")
        assert len(towels) == 2 and "towel" in kb.types


def test_a_new_kind_for_a_stranger_said_to_be_somewhere_is_both_learnt(
    understander: Understander,
) -> None:
    result = read(understander, "bring a towel to Priya in the kitchen")
    assert result.error is None and result.new_kinds == ("towel",)
    assert result.strangers == ("priya",)


def test_a_plan_reply_carries_the_goal_it_planned() -> None:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        reply = Dialogue(kb, load_parser(), Planner()).handle("give Mary a coke")
    assert reply.goal is not None
    assert [(c.pred.value, c.target) for c in reply.goal.conditions] == [("isHeld", "mary")]


def test_a_new_kind_the_lemmatizer_cuts_short_is_the_word_as_typed(
    understander: Understander,
) -> None:
    result = read(understander, "can you find a charger")
    assert result.error is None and result.new_kinds == ("charger",)


def test_a_new_kind_with_a_number_is_still_a_kind(understander: Understander) -> None:
    result = read(understander, "bring me two towels")
    assert result.error is None and result.new_kinds == ("towel",)
