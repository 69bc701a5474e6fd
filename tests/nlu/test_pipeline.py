"""The real stanza pipeline on the shipped models: one parsing behaviour per test."""

from __future__ import annotations

import os
import socket
import subprocess
import sys
from pathlib import Path

import pytest

from chatbot.nlu.parse import Parse, Sentence, Word
from chatbot.nlu.pipeline import MODELS_DIR, ModelsMissingError, Parser, load_parser

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def parser() -> Parser:
    return load_parser()


def only_sentence(parse: Parse) -> Sentence:
    assert len(parse.sentences) == 1, [[w.text for w in s.words] for s in parse.sentences]
    return parse.sentences[0]


def word(sentence: Sentence, text: str) -> Word:
    return next(w for w in sentence.words if w.text == text)


def head_of(sentence: Sentence, text: str) -> str:
    return sentence.word(word(sentence, text).head).text


def test_the_recipient_of_give_is_iobj(parser: Parser) -> None:
    s = only_sentence(parser.parse("give Mary two apples"))
    assert (word(s, "Mary").deprel, head_of(s, "Mary")) == ("iobj", "give")
    assert word(s, "apples").deprel == "obj"
    assert word(s, "two").deprel == "nummod"


def test_me_after_bring_is_iobj(parser: Parser) -> None:
    s = only_sentence(parser.parse("bring me a coke"))
    assert word(s, "me").deprel == "iobj"
    assert word(s, "coke").deprel == "obj"


def test_an_addressed_robot_is_a_vocative(parser: Parser) -> None:
    s = only_sentence(parser.parse("Robot, find Mary"))
    assert word(s, "Robot").deprel == "vocative"
    assert s.root() == word(s, "find")


def test_stacked_adjectives_both_modify_the_noun(parser: Parser) -> None:
    s = only_sentence(parser.parse("bring me the big red cup"))
    assert [(word(s, a).deprel, head_of(s, a)) for a in ("big", "red")] == [("amod", "cup")] * 2


def test_pick_up_has_a_particle(parser: Parser) -> None:
    s = only_sentence(parser.parse("pick up the cup"))
    assert word(s, "up").deprel == "compound:prt"


def test_look_for_takes_an_oblique_with_case_for(parser: Parser) -> None:
    s = only_sentence(parser.parse("look for the cup"))
    assert (word(s, "cup").deprel, word(s, "for").deprel) == ("obl", "case")


def test_living_room_is_a_compound(parser: Parser) -> None:
    s = only_sentence(parser.parse("go to the living room"))
    assert (word(s, "living").deprel, head_of(s, "living")) == ("compound", "room")


def test_a_possessive_s_is_split_off_as_case(parser: Parser) -> None:
    s = only_sentence(parser.parse("give me Mary's cup"))
    assert (word(s, "Mary").deprel, head_of(s, "Mary")) == ("nmod:poss", "cup")
    assert word(s, "'s").deprel == "case"


def test_chained_clauses_are_conjuncts_of_the_first_verb(parser: Parser) -> None:
    s = only_sentence(parser.parse("grasp a cup, go to the living room and give it to her"))
    assert [(word(s, v).deprel, head_of(s, v)) for v in ("go", "give")] == [("conj", "grasp")] * 2


def test_a_polite_question_is_rooted_in_its_verb(parser: Parser) -> None:
    s = only_sentence(parser.parse("could you please bring me a coke?"))
    assert s.root() == word(s, "bring")
    assert word(s, "please").deprel == "discourse"


def test_a_location_statement_is_rooted_in_the_place(parser: Parser) -> None:
    s = only_sentence(parser.parse("the coke is in the kitchen"))
    assert s.root() == word(s, "kitchen")
    assert word(s, "coke").deprel == "nsubj"


def test_a_container_phrase_keeps_its_object(parser: Parser) -> None:
    s = only_sentence(parser.parse("move the can of pepsi to the kitchen"))
    assert (word(s, "can").deprel, word(s, "pepsi").deprel) == ("obj", "nmod")


def test_a_capitalised_command_stays_one_sentence(parser: Parser) -> None:
    assert len(parser.parse("Bring me a coke from the kitchen").sentences) == 1


def test_two_commands_with_full_stops_are_two_sentences(parser: Parser) -> None:
    assert len(parser.parse("Grasp a cup. Go to the kitchen.").sentences) == 2


def test_a_line_break_ends_a_sentence(parser: Parser) -> None:
    assert len(parser.parse("grasp a cup\ngo to the kitchen").sentences) == 2


def test_empty_text_has_no_sentences(parser: Parser) -> None:
    assert parser.parse("  ").sentences == ()


def test_each_sentence_has_one_root_and_ids_from_one(parser: Parser) -> None:
    parse = parser.parse("Hey robot, take the apple that is on the table to Lisa. Thanks!")
    for s in parse.sentences:
        assert [w.id for w in s.words] == list(range(1, len(s.words) + 1))
        assert sum(w.head == 0 for w in s.words) == 1


def test_loading_never_opens_a_network_connection(monkeypatch: pytest.MonkeyPatch) -> None:
    def refuse(*args: object, **kwargs: object) -> None:
        raise AssertionError("the loader tried to open a network connection")

    monkeypatch.setattr(socket.socket, "connect", refuse)
    monkeypatch.setattr(socket, "create_connection", refuse)
    monkeypatch.setenv("HTTPS_PROXY", "http://127.0.0.1:9")
    monkeypatch.setenv("HTTP_PROXY", "http://127.0.0.1:9")
    assert load_parser().parse("find Mary").sentences


def test_a_folder_without_models_is_reported(tmp_path: Path) -> None:
    with pytest.raises(ModelsMissingError):
        load_parser(tmp_path)


def test_loading_and_parsing_print_nothing_on_stdout() -> None:
    code = "from chatbot.nlu.pipeline import load_parser; load_parser().parse('bring me a coke')"
    env = {**os.environ, "HTTPS_PROXY": "http://127.0.0.1:9"}
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          cwd=ROOT, env=env, timeout=120, check=True)
    assert done.stdout == ""


def test_the_shipped_models_fit_the_size_budget() -> None:
    total = sum(p.stat().st_size for p in MODELS_DIR.glob("*.pt"))
    assert 0 < total <= 60 * 1024 * 1024
