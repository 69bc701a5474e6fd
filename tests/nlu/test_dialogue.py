"""The dialogue manager: questions, answers that rewrite the goal, knowledge, corrections."""

from __future__ import annotations

import pytest

from asp.planner import Planner
from asp.request import plan_frames
from chatbot.dialogue import Dialogue, Reply, ReplyKind
from chatbot.nlu.checks import looks_like_command
from chatbot.nlu.conllu import parse_from_conllu
from chatbot.nlu.parse import Parse
from kb.facts import Fact, Pred
from kb.snapshot import Source
from kb.store import KnowledgeBase
from kb.world import load_world

PARSES = {
    "bring the blue book to James": """
1 bring bring VERB VB _ 0 root
2 the the DET DT _ 4 det
3 blue blue ADJ JJ _ 4 amod
4 book book NOUN NN _ 1 obj
5 to to ADP IN _ 6 case
6 James James PROPN NNP _ 1 obl
""",
    "bring me the cup from the table": """
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 the the DET DT _ 4 det
4 cup cup NOUN NN _ 1 obj
5 from from ADP IN _ 7 case
6 the the DET DT _ 7 det
7 table table NOUN NN _ 1 obl
""",
    "bring me a coke": """
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 a a DET DT _ 4 det
4 coke coke NOUN NN _ 1 obj
""",
    "bring me a pepsi": """
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 a a DET DT _ 4 det
4 pepsi pepsi NOUN NN _ 1 obj
""",
    "bring me a coke from the kitchen": """
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 a a DET DT _ 4 det
4 coke coke NOUN NN _ 1 obj
5 from from ADP IN _ 7 case
6 the the DET DT _ 7 det
7 kitchen kitchen NOUN NN _ 1 obl
""",
    "give Lisa the book": """
1 give give VERB VB _ 0 root
2 Lisa Lisa PROPN NNP _ 1 iobj
3 the the DET DT _ 4 det
4 book book NOUN NN _ 1 obj
""",
    "find Mary": """
1 find find VERB VB _ 0 root
2 Mary Mary PROPN NNP _ 1 obj
""",
    "give her the book": """
1 give give VERB VB _ 0 root
2 her she PRON PRP _ 1 iobj
3 the the DET DT _ 4 det
4 book book NOUN NN _ 1 obj
""",
    "give it to Mary": """
1 give give VERB VB _ 0 root
2 it it PRON PRP _ 1 obj
3 to to ADP IN _ 4 case
4 Mary Mary PROPN NNP _ 1 obl
""",
    "take the book off the desk and put it down": """
1 take take VERB VB _ 0 root
2 the the DET DT _ 3 det
3 book book NOUN NN _ 1 obj
4 off off ADP IN _ 6 case
5 the the DET DT _ 6 det
6 desk desk NOUN NN _ 1 obl
7 and and CCONJ CC _ 8 cc
8 put put VERB VB _ 1 conj
9 it it PRON PRP _ 8 obj
10 down down ADP RP _ 8 compound:prt
""",
    "don't bring the beer": """
1 do do AUX VB _ 3 aux
2 n't not PART RB _ 3 advmod
3 bring bring VERB VB _ 0 root
4 the the DET DT _ 5 det
5 beer beer NOUN NN _ 3 obj
""",
    "bring me a unicorn": """
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 a a DET DT _ 4 det
4 unicorn unicorn NOUN NN _ 1 obj
""",
    "bring me a red apple": """
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 a a DET DT _ 5 det
4 red red ADJ JJ _ 5 amod
5 apple apple NOUN NN _ 1 obj
""",
    "and then go to the kitchen": """
1 and and CCONJ CC _ 3 cc
2 then then ADV RB _ 3 advmod
3 go go VERB VB _ 0 root
4 to to ADP IN _ 6 case
5 the the DET DT _ 6 det
6 kitchen kitchen NOUN NN _ 3 obl
""",
    "go to the kitchen": """
1 go go VERB VB _ 0 root
2 to to ADP IN _ 4 case
3 the the DET DT _ 4 det
4 kitchen kitchen NOUN NN _ 1 obl
""",
    "bring me the cup from the dining table": """
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 the the DET DT _ 4 det
4 cup cup NOUN NN _ 1 obj
5 from from ADP IN _ 8 case
6 the the DET DT _ 8 det
7 dining dining NOUN NN _ 8 compound
8 table table NOUN NN _ 1 obl
""",
}


class TableParser:
    """Parses only the commands above: answers must never need the parser."""

    def __init__(self) -> None:
        self.calls: list[str] = []

    def parse(self, text: str) -> Parse:
        self.calls.append(text)
        return parse_from_conllu(PARSES[text], text)


@pytest.fixture
def kb() -> KnowledgeBase:
    return KnowledgeBase.from_world(load_world(None))


@pytest.fixture
def dialogue(kb: KnowledgeBase) -> Dialogue:
    return Dialogue(kb, TableParser(), Planner(time_limit_s=20))


def _say(dialogue: Dialogue, *lines: str) -> Reply:
    reply = None
    for line in lines:
        reply = dialogue.handle(line)
    assert reply is not None
    return reply


def test_the_table_asks_which_table_with_the_choices(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "bring me the cup from the table")
    assert reply.kind is ReplyKind.QUESTION
    assert reply.text == "Which table: the kitchen table, the dining table or the living table?"
    assert set(reply.choices) == {"kitchen_table", "dining_table", "living_table"}


def test_the_answer_to_which_rewrites_the_source_and_plans(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "bring me the cup from the table", "the dining table")
    assert reply.kind is ReplyKind.PLAN and reply.frames[0].source == "dining_table"


def test_an_answer_by_a_distinctive_word_picks_the_choice(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "bring me the cup from the table", "the living one")
    assert reply.frames[0].source == "living_table"


def test_an_answer_that_fits_no_choice_asks_again(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "bring me the cup from the table", "banana bread")
    assert reply.kind is ReplyKind.QUESTION and reply.text.startswith("Sorry, I didn't get that.")


def test_a_new_command_instead_of_an_answer_is_taken_as_a_command(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "bring me the cup from the table", "go to the kitchen")
    assert reply.kind is ReplyKind.PLAN and reply.frames[0].goal == "kitchen"


def _guessed_place(reply: Reply) -> str:
    """Return where the plan of ``reply`` assumed (guessed) the thing sought first is."""
    assert reply.plan is not None
    guessed = [a for a in reply.plan.assumptions if a.source is Source.GUESSED]
    assert guessed, "the plan should rest on a guess"
    return str(guessed[0].fact.args[1])


def test_a_thing_known_nowhere_is_searched_for_without_a_question(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "bring me a coke")
    assert reply.kind is ReplyKind.PLAN and dialogue.pending is None


def test_the_plan_says_where_it_looks_first_from_its_own_guess(
    dialogue: Dialogue, kb: KnowledgeBase
) -> None:
    reply = _say(dialogue, "bring me a coke")
    place = kb.snapshot().entities[_guessed_place(reply)].label
    assert f"I don't know where a coke is; I'll look on the {place}" in reply.text


def test_a_thing_with_a_place_said_gets_no_guess(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "bring me a coke from the kitchen")
    assert reply.kind is ReplyKind.PLAN and "I don't know where" not in reply.text


def test_a_hint_after_the_plan_is_a_told_assumption(dialogue: Dialogue, kb: KnowledgeBase) -> None:
    reply = _say(dialogue, "bring me a coke", "I think it's in the cupboard")
    snapshot = kb.snapshot()
    told = [
        a.fact.args[0]
        for a in snapshot.assumptions
        if a.source is Source.TOLD and a.fact == Fact(Pred.IS_PLACED, (a.fact.args[0], "cupboard"))
    ]
    assert reply.kind is ReplyKind.ACK and reply.frames == dialogue.last_frames
    assert [snapshot.entities[str(t)].type for t in told] == ["coke"]


def test_the_hint_outranks_the_guess_when_the_task_is_replanned(
    dialogue: Dialogue, kb: KnowledgeBase
) -> None:
    first = _say(dialogue, "bring me a coke")
    guess = _guessed_place(first)
    hinted = "cupboard" if guess != "cupboard" else "fridge"
    _say(dialogue, f"try the {hinted}")
    again = plan_frames(first.frames, kb.snapshot(), Planner(time_limit_s=20))
    looked = [s.args[1] for s in again.steps if s.action == "findObj"]
    assert looked[:1] == [hinted]


def test_the_hint_is_said_back_with_its_place(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "bring me a coke", "it's in the cupboard")
    assert reply.text == "OK, I'll look for a coke in the cupboard in the kitchen first."


def test_a_hint_keeps_the_colour_asked_for(dialogue: Dialogue, kb: KnowledgeBase) -> None:
    _say(dialogue, "bring me a red apple", "they're on the counter")
    facts = kb.snapshot().assumed_facts()
    on_counter = [f.args[0] for f in facts if f.pred is Pred.IS_PLACED and f.args[1] == "counter"]
    assert on_counter and all(Fact(Pred.COLOUR, (t, "red")) in facts for t in on_counter)


def test_the_same_hint_twice_is_one_told_thing(dialogue: Dialogue, kb: KnowledgeBase) -> None:
    _say(dialogue, "bring me a coke", "it's in the cupboard", "I think it's in the cupboard")
    told = [a.fact for a in kb.assumptions() if a.source is Source.TOLD]
    assert len([f for f in told if f.pred is Pred.IS_PLACED and f.args[1] == "cupboard"]) == 1


def test_a_place_to_try_if_not_there_is_looked_at_too(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "bring me a coke", "it's in the cupboard", "if not, try the fridge")
    assert reply.text == "OK, I'll also look for a coke on the fridge in the kitchen."


def test_i_dont_know_to_a_search_lets_it_go_on(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "bring me a coke", "I don't know")
    assert reply.kind is ReplyKind.ACK and reply.frames == ()


def test_a_command_after_a_search_is_no_hint(dialogue: Dialogue, kb: KnowledgeBase) -> None:
    _say(dialogue, "bring me a coke")
    before = set(kb.assumptions())
    reply = _say(dialogue, "go to the kitchen")
    assert reply.kind is ReplyKind.PLAN and [f.goal for f in reply.frames] == ["kitchen"]
    assert set(kb.assumptions()) == before


def test_and_then_extends_the_task(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "bring me a coke", "and then go to the kitchen")
    assert reply.kind is ReplyKind.PLAN
    assert [(f.object, f.goal) for f in reply.frames] == [("coke", "speaker"), (None, "kitchen")]


def test_a_place_named_without_a_search_is_no_hint(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "bring me the cup from the dining table", "in the cupboard")
    assert reply.kind is not ReplyKind.ACK or not reply.frames


def test_a_statement_of_where_a_thing_is_becomes_a_told_assumption(
    dialogue: Dialogue, kb: KnowledgeBase
) -> None:
    reply = _say(dialogue, "the pepsi is in the fridge")
    told = [
        a for a in kb.assumptions() if a.fact.pred is Pred.IS_PLACED and a.fact.args[1] == "fridge"
    ]
    assert reply.kind is ReplyKind.ACK
    assert reply.text == "OK, I'll remember that the pepsi is in the fridge."
    assert len(told) == 1 and told[0].source is Source.TOLD


def test_after_being_told_where_it_is_the_robot_does_not_ask(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "the pepsi is in the fridge", "bring me a pepsi")
    assert reply.kind is ReplyKind.PLAN


def test_a_statement_of_where_a_person_is_becomes_an_assumption(
    dialogue: Dialogue, kb: KnowledgeBase
) -> None:
    _say(dialogue, "Mary is in the bedroom")
    assert kb.is_assumed(Fact(Pred.IN_ROOM, ("mary", "bedroom")))


def test_a_statement_about_the_thing_searched_for_steers_the_search(
    dialogue: Dialogue, kb: KnowledgeBase
) -> None:
    reply = _say(dialogue, "bring me a coke", "the coke is in the kitchen")
    facts = kb.snapshot().assumed_facts()
    assert reply.kind is ReplyKind.ACK
    assert reply.text == "OK, I'll look for a coke in the kitchen first."
    assert any(f.pred is Pred.IN_ROOM and f.args[1] == "kitchen" for f in facts)


def test_an_unknown_person_is_asked_about(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "give Lisa the book")
    assert reply.kind is ReplyKind.QUESTION and reply.text == "Who is Lisa?"


def test_the_answer_about_a_person_teaches_the_kb(dialogue: Dialogue, kb: KnowledgeBase) -> None:
    reply = _say(dialogue, "give Lisa the book", "she is my sister, she is in the guest bedroom")
    person = next(e for e in kb.entities().values() if e.name == "Lisa")
    assert person.type == "female"
    assert kb.is_assumed(Fact(Pred.IN_ROOM, (person.id, "guest_bedroom")))
    assert reply.frames[0].goal == person.id



def test_her_in_a_later_turn_is_the_person_found_before(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "find Mary", "give her the book")
    assert reply.frames[0].goal == "mary"


def test_an_unresolved_it_is_asked_and_the_answer_fills_it(dialogue: Dialogue) -> None:
    first = _say(dialogue, "give it to Mary")
    reply = _say(dialogue, "the red book")
    assert first.text == "What do you mean by 'it'?"
    assert reply.frames[0].object == "book"
    assert any(m.value == "red" for m in reply.frames[0].modifiers)


def test_a_put_without_a_place_asks_where_and_the_answer_is_the_goal(dialogue: Dialogue) -> None:
    first = _say(dialogue, "take the book off the desk and put it down")
    reply = _say(dialogue, "on the bookshelf")
    assert first.text == "Where should I put the book?"
    assert reply.frames[1].goal == "bookshelf"


def test_confirmation_yes_plans(kb: KnowledgeBase) -> None:
    dialogue = Dialogue(kb, TableParser(), Planner(time_limit_s=20), confirm=True)
    first = _say(dialogue, "bring me a coke from the kitchen")
    reply = _say(dialogue, "yes")
    assert first.text == "Shall I bring you a coke from the kitchen?"
    assert reply.kind is ReplyKind.PLAN


def test_confirmation_no_drops_the_task(kb: KnowledgeBase) -> None:
    dialogue = Dialogue(kb, TableParser(), Planner(time_limit_s=20), confirm=True)
    reply = _say(dialogue, "bring me a coke from the kitchen", "no")
    assert reply.kind is ReplyKind.CANCELLED and dialogue.pending is None


def test_a_correction_names_the_other_place(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "bring me the cup from the table", "the kitchen table",
                 "no, the dining table")
    assert reply.kind is ReplyKind.PLAN and reply.frames[0].source == "dining_table"


def test_the_other_one_asks_among_the_choices_left(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "bring me the cup from the table", "the kitchen table",
                 "no, the other one")
    assert reply.text == "Which table: the dining table or the living table?"


def test_a_correction_of_colour_changes_the_object(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "bring me the cup from the dining table", "no, the red one")
    found = {(m.attr.value, m.of, m.value) for m in reply.frames[0].modifiers}
    assert ("colour", "cup", "red") in found


def test_never_mind_cancels_the_question(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "bring me the cup from the table", "never mind")
    assert reply.kind is ReplyKind.CANCELLED and dialogue.pending is None


def test_dont_is_acknowledged_and_nothing_is_planned(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "don't bring the beer")
    assert reply.kind is ReplyKind.ACK and reply.text == "All right, I won't bring you the beer."


def test_a_thing_of_a_kind_never_heard_of_is_looked_for_and_said_so(
    dialogue: Dialogue, kb: KnowledgeBase
) -> None:
    reply = _say(dialogue, "bring me a unicorn")
    assert reply.kind is ReplyKind.PLAN and "haven't heard of a unicorn" in reply.text
    assert "unicorn" in kb.types


def test_empty_input_gets_a_clear_reply(dialogue: Dialogue) -> None:
    assert _say(dialogue, "   ").kind is ReplyKind.CANNOT


def test_a_reply_kind_and_its_payload_go_together() -> None:
    with pytest.raises(ValueError):
        Reply("plan?", ReplyKind.PLAN)


def test_a_person_known_nowhere_is_searched_for_and_a_hint_about_him_assumed(
    dialogue: Dialogue, kb: KnowledgeBase
) -> None:
    first = _say(dialogue, "bring the blue book to James")
    reply = _say(dialogue, "he is in the kitchen")
    assert first.kind is ReplyKind.PLAN and "I don't know where James is" in first.text
    assert kb.is_assumed(Fact(Pred.IN_ROOM, ("james", "kitchen")))
    assert reply.kind is ReplyKind.ACK
    assert reply.text == "OK, I'll look for James in the kitchen first."


def test_stop_says_it_stops(dialogue: Dialogue) -> None:
    reply = _say(dialogue, "bring me the cup from the table", "stop")
    assert reply.kind is ReplyKind.CANCELLED and "stop" in reply.text


def test_why_asks_the_caller_to_explain(dialogue: Dialogue) -> None:
    assert _say(dialogue, "why?").kind is ReplyKind.EXPLAIN


def test_a_command_after_an_aside_is_no_answer(dialogue: Dialogue) -> None:
    lexicon = dialogue.lexicon()
    assert looks_like_command("hmm. go to the kitchen", lexicon)
    aside = "Which books? Ah, whatever. Bring James a pepsi."
    assert looks_like_command(aside, lexicon, after_first=True)
    assert not looks_like_command("the kitchen one, please", lexicon)
