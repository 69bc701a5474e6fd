"""Statements of fact: any verb of place or state, several facts, owners, new people.

The clause readers need no parser; the dialogue tests run the real pipeline and the
planner on the default house, whose KB knows the people but not Lisa and few things.
"""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from asp.planner import Planner
from chatbot.dialogue import Dialogue, ReplyKind
from chatbot.nlu.coref import Discourse
from chatbot.nlu.mentions import Mention, MentionKind
from chatbot.nlu.pipeline import load_parser
from chatbot.nlu.statements import Statement, statement_of
from chatbot.nlu.teach import introduce_person, learn
from chatbot.nlu.understand import Parser
from kb.facts import Fact, Pred
from kb.lexicon import Lexicon
from kb.snapshot import Source
from kb.store import KnowledgeBase
from kb.world import load_world


@pytest.fixture
def kb() -> Iterator[KnowledgeBase]:
    with KnowledgeBase.from_world(load_world(None)) as store:
        yield store


@pytest.fixture(scope="module")
def parser() -> Parser:
    return load_parser()


@pytest.fixture
def dialogue(kb: KnowledgeBase, parser: Parser) -> Dialogue:
    return Dialogue(kb, parser, Planner())


def _read(text: str, kb: KnowledgeBase, discourse: Discourse | None = None) -> Statement:
    found = statement_of(text, Lexicon.from_snapshot(kb.snapshot()), discourse)
    assert found is not None, f"{text!r} should be a statement"
    return found


def _places(statement: Statement) -> list[tuple[str | None, str | None]]:
    return [
        (t.thing.sense.name if t.thing else t.new_name, t.place.name if t.place else None)
        for t in statement.facts
    ]


def _told(kb: KnowledgeBase, fact: Fact) -> bool:
    return any(a.fact == fact and a.source is Source.TOLD for a in kb.snapshot().assumptions)


def test_any_verb_of_state_states_a_place(kb: KnowledgeBase) -> None:
    assert _places(_read("Mary is reading in the study", kb)) == [("mary", "study")]


def test_a_verb_of_going_states_where_someone_is_now(kb: KnowledgeBase) -> None:
    assert _places(_read("james just went to the bedroom", kb)) == [("james", "bedroom")]


def test_a_room_named_as_people_name_it_is_the_house_room(kb: KnowledgeBase) -> None:
    assert _places(_read("James is in the guest room", kb)) == [("james", "guest_bedroom")]


def test_furniture_synonyms_are_the_house_furniture(kb: KnowledgeBase) -> None:
    lexicon = Lexicon.from_snapshot(kb.snapshot())
    senses = [lexicon.sense(w) for w in ("night table", "couch", "sitting room", "bookcase")]
    assert [s.name if s else None for s in senses] == [
        "nightstand", "sofa", "living_room", "bookshelf"
    ]


def test_several_facts_in_one_sentence_are_each_kept(kb: KnowledgeBase) -> None:
    statement = _read("the apple is on the counter and the remote is on the bed", kb)
    assert _places(statement) == [("apple", "counter"), ("remote", "bed")]


def test_a_fact_with_its_verb_left_out_follows_the_one_before(kb: KnowledgeBase) -> None:
    statement = _read("There's a beer in the fridge and two cokes on the dining table", kb)
    assert _places(statement) == [("beer", "fridge"), ("coke", "dining_table")]
    assert statement.facts[1].thing is not None and statement.facts[1].thing.number == 2


def test_a_possessive_pronoun_keeps_the_owner(kb: KnowledgeBase) -> None:
    discourse = Discourse()
    discourse.remember(Mention(MentionKind.ENTITY, "Mary", 0, 0, "mary", "human", gender="female"))
    (fact,) = _read("her bowl is in the cupboard", kb, discourse).facts
    assert fact.owner == "mary"


def test_a_told_owner_becomes_a_told_owner_fact(kb: KnowledgeBase) -> None:
    lesson = learn(kb, _read("Mary's cup is on the dining table", kb))
    (cup,) = lesson.learned[0].ids
    assert _told(kb, Fact(Pred.OWNER, (cup, "mary")))


def test_the_thing_left_somewhere_is_the_fact_and_its_owner_the_subject(
    kb: KnowledgeBase,
) -> None:
    (fact,) = _read("Mary left her cup on the dining table", kb).facts
    assert fact.thing is not None and (fact.thing.sense.name, fact.owner) == ("cup", "mary")


def test_a_command_is_no_statement(kb: KnowledgeBase) -> None:
    lexicon = Lexicon.from_snapshot(kb.snapshot())
    commands = ("put the cup on the sofa", "go to the kitchen", "the coke that is in the kitchen")
    assert [statement_of(c, lexicon) for c in commands] == [None, None, None]


def test_a_command_said_with_a_fact_is_kept_as_the_rest(kb: KnowledgeBase) -> None:
    statement = _read("give Lisa a cup, she is in the bedroom", kb)
    assert statement.rest == "give Lisa a cup"
    assert _places(statement) == [("Lisa", "bedroom")]


def test_there_is_statements_carry_the_number(kb: KnowledgeBase) -> None:
    (fact,) = _read("there are three apples on the sofa", kb).facts
    assert fact.thing is not None and fact.thing.number == 3


def test_a_place_that_fits_several_is_asked_about_and_nothing_assumed(kb: KnowledgeBase) -> None:
    before = kb.snapshot().assumptions
    lesson = learn(kb, _read("the cup is on the table", kb))
    assert not lesson.learned and "which table" in lesson.unclear[0]
    assert kb.snapshot().assumptions == before


def test_a_person_introduced_gets_her_name_as_id(kb: KnowledgeBase) -> None:
    person = introduce_person(kb, "Lisa", "female", None)
    assert (person.id, person.type, person.name) == ("lisa", "female", "Lisa")


def test_a_name_taken_already_is_not_reused(kb: KnowledgeBase) -> None:
    kb.add_entity("female", id_hint="zoe", name="Zoe", exact=True)
    kb.remove_entity("zoe")
    assert kb.add_entity("female", id_hint="zoe", exact=True).id == "zoe_1"


def test_told_whereabouts_replace_an_older_sighting(kb: KnowledgeBase) -> None:
    assert kb.holds(Fact(Pred.IS_NEAR, ("jamie", "desk")))
    learn(kb, _read("Jamie is in the kitchen", kb))
    snapshot = kb.snapshot()
    assert Fact(Pred.IS_NEAR, ("jamie", "desk")) not in snapshot.believed_facts()
    assert _told(kb, Fact(Pred.IN_ROOM, ("jamie", "kitchen")))


def test_a_person_introduced_by_statement_can_be_served_by_name(dialogue: Dialogue) -> None:
    ack = dialogue.handle("Lisa is my sister. She's in the guest room.")
    reply = dialogue.handle("give Lisa the blue book")
    assert ack.kind is ReplyKind.ACK
    assert reply.kind is ReplyKind.PLAN and reply.frames[0].goal == "lisa"


def test_a_person_introduced_by_statement_is_a_pronoun_referent(dialogue: Dialogue) -> None:
    dialogue.handle("There's a guy called Peter in the dining room.")
    reply = dialogue.handle("give him the blue book")
    assert reply.kind is ReplyKind.PLAN and reply.frames[0].goal == "peter"


def test_a_statement_inside_a_command_is_learned_and_the_command_run(
    dialogue: Dialogue, kb: KnowledgeBase
) -> None:
    reply = dialogue.handle("give Lisa the blue book, she is in the bedroom")
    assert reply.frames and reply.frames[0].goal == "lisa"
    assert _told(kb, Fact(Pred.IN_ROOM, ("lisa", "bedroom")))


def test_a_told_thing_and_its_place_are_referents(dialogue: Dialogue) -> None:
    reply = dialogue.handle("The sponge is in the kitchen. Go there and get it.")
    assert reply.kind is ReplyKind.PLAN
    assert [(f.action.value, f.object or f.goal) for f in reply.frames] == [
        ("move", "kitchen"), ("get", "sponge")
    ]


def test_a_pronoun_for_a_told_thing_keeps_its_colour(dialogue: Dialogue) -> None:
    dialogue.handle("The white bowl is on the kitchen table.")
    reply = dialogue.handle("Put it on the dining table.")
    colours = [m.value for m in reply.frames[0].modifiers if m.attr.value == "colour"]
    assert reply.kind is ReplyKind.PLAN and colours == ["white"]


def test_a_person_named_with_what_they_are_to_the_speaker_is_introduced(
    kb: KnowledgeBase,
) -> None:
    (fact,) = _read("My friend Tom is in the living room", kb).facts
    assert (fact.new_name, fact.place.name if fact.place else None) == ("Tom", "living_room")


def test_a_thing_the_robot_has_no_word_for_is_a_new_kind_it_learns(kb: KnowledgeBase) -> None:
    statement = _read("Two towels are on the nightstand", kb)
    lesson = learn(kb, statement)
    assert statement.new_kinds == ("towel",) and lesson.learned and not lesson.unclear


def test_a_pronoun_for_a_told_thing_keeps_its_owner(dialogue: Dialogue) -> None:
    dialogue.handle("Mary left her cup on the dining table.")
    reply = dialogue.handle("Bring it back to her.")
    owners = [m.value for m in reply.frames[0].modifiers if m.attr.value == "owner"]
    assert reply.frames[0].goal == "mary" and owners == ["mary"]


def test_she_says_the_gender_of_a_person_named_before_her(kb: KnowledgeBase) -> None:
    learn(kb, _read("give Lisa a cup, she is in the bedroom", kb))
    assert kb.snapshot().entities["lisa"].type == "female"


def test_people_joined_by_and_before_a_plural_verb_share_the_place(kb: KnowledgeBase) -> None:
    facts = _read("Mary and Alex are in the living room", kb).facts
    said = {(f.thing.sense.name if f.thing else None, f.place.name if f.place else None)
            for f in facts}
    assert said == {("mary", "living_room"), ("alex", "living_room")}


def test_there_is_a_thing_of_a_new_kind_somewhere(kb: KnowledgeBase) -> None:
    found = _read("There's a towel on the guest bed.", kb)
    assert found.new_kinds == ("towel",) and _places(found) == [("towel", "guest_bed")]


def test_a_question_about_it_names_the_thing_it_stands_for(dialogue: Dialogue) -> None:
    dialogue.handle("There's a towel on the guest bed.")
    reply = dialogue.handle("Put it on the desk in the kitchen.")  # no desk there: which?
    assert reply.kind is ReplyKind.QUESTION and reply.text.startswith("The towel ")


def test_a_hint_naming_a_kind_of_place_asks_which(dialogue: Dialogue) -> None:
    dialogue.handle("Find James.")  # nobody said which room is James's
    reply = dialogue.handle("he is in his room")
    assert reply.kind is ReplyKind.CANNOT and "which room" in reply.text


def test_his_room_is_the_room_he_is_known_to_be_in(kb: KnowledgeBase, parser: Parser) -> None:
    dialogue = Dialogue(kb, parser, Planner())  # the house was told Alex is in the bedroom
    reply = dialogue.handle("Alex is sleeping in his room.")
    assert reply.kind is ReplyKind.ACK and "bedroom" in reply.text
    assert dialogue.handle("Bring him a water.").frames[0].goal == "alex"


@pytest.mark.parametrize("text", ["sarah is sitting on the sofa", "my friend tom is on the sofa"])
def test_a_name_in_lower_case_where_only_a_person_fits_is_a_person(
    kb: KnowledgeBase, text: str
) -> None:
    [(name, place)] = _places(_read(text, kb))
    assert name is not None and name[0].isupper() and place == "sofa"


def test_a_plural_with_no_number_is_more_than_one(kb: KnowledgeBase) -> None:
    lesson = learn(kb, _read("The towels are on the guest bed.", kb))
    towels = kb.snapshot().of_type("towel")
    assert len(towels) == 2 and lesson.learned


def test_things_said_together_share_the_place_said_after_them(kb: KnowledgeBase) -> None:
    places = _places(_read("theres a red mug and a blue mug on the counter", kb))
    assert places == [("mug", "counter"), ("mug", "counter")]


def test_whose_a_thing_is_and_where_it_is_are_both_kept(kb: KnowledgeBase) -> None:
    [fact] = _read("that cup on the nightstand is alex's", kb).facts
    assert (fact.owner, fact.place.name if fact.place else None) == ("alex", "nightstand")
