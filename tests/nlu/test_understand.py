"""Text -> Understanding: cleaning, errors for a person, questions, and the JSON shape."""

from __future__ import annotations

from nlu_helpers import FakeParser, lexicon, understand

from chatbot.nlu.conllu import parse_from_conllu
from chatbot.nlu.parse import Parse
from chatbot.nlu.understand import MAX_CHARS, Understander, clean_text

BRING_ME_A_COKE = """
# text = bring me a coke
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 a a DET DT _ 4 det
4 coke coke NOUN NN _ 1 obj
"""

GIBBERISH = """
# text = blorp zant quix
1 blorp blorp NOUN NN _ 0 root
2 zant zant NOUN NN _ 3 compound
3 quix quix NOUN NN _ 1 appos
"""

BRING_ME_A_UNICORN = """
# text = bring me a unicorn
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 a a DET DT _ 4 det
4 unicorn unicorn NOUN NN _ 1 obj
"""

BRING_A_COKE_FROM_THE_BLORP = """
# text = bring a coke from the blorp
1 bring bring VERB VB _ 0 root
2 a a DET DT _ 3 det
3 coke coke NOUN NN _ 1 obj
4 from from ADP IN _ 6 case
5 the the DET DT _ 6 det
6 blorp blorp NOUN NN _ 1 obl
"""

PUT_THE_SOFA_IN_THE_CUP = """
# text = put the sofa in the cup
1 put put VERB VB _ 0 root
2 the the DET DT _ 3 det
3 sofa sofa NOUN NN _ 1 obj
4 in in ADP IN _ 6 case
5 the the DET DT _ 6 det
6 cup cup NOUN NN _ 1 obl
"""

PUT_THE_CUP_IN_THE_APPLE = """
# text = put the cup in the apple
1 put put VERB VB _ 0 root
2 the the DET DT _ 3 det
3 cup cup NOUN NN _ 1 obj
4 in in ADP IN _ 6 case
5 the the DET DT _ 6 det
6 apple apple NOUN NN _ 1 obl
"""

GIVE_MARY_A_BILLION_APPLES = """
# text = give Mary a billion apples
1 give give VERB VB _ 0 root
2 Mary Mary PROPN NNP _ 1 iobj
3 a a DET DT _ 4 det
4 billion billion NUM CD _ 5 nummod
5 apples apple NOUN NNS _ 1 obj
"""

TELL_ME_HOW_MANY_COKES = """
# text = tell me how many cokes are on the cupboard
1 tell tell VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 how how ADV WRB _ 4 advmod
4 many many ADJ JJ _ 5 amod
5 cokes coke NOUN NNS _ 9 nsubj
6 are be AUX VBP _ 9 cop
7 on on ADP IN _ 9 case
8 the the DET DT _ 9 det
9 cupboard cupboard NOUN NN _ 1 ccomp
"""

GIVE_LISA_THE_APPLE = """
# text = give Lisa the apple
1 give give VERB VB _ 0 root
2 Lisa Lisa PROPN NNP _ 1 iobj
3 the the DET DT _ 4 det
4 apple apple NOUN NN _ 1 obj
"""

PUT_THE_CUP_DOWN = """
# text = put the cup down
1 put put VERB VB _ 0 root
2 the the DET DT _ 3 det
3 cup cup NOUN NN _ 1 obj
4 down down ADP RP _ 1 compound:prt
"""

ASP_ATTACK = """
# text = bring me a coke :- not goal. #show.
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 a a DET DT _ 4 det
4 coke coke NOUN NN _ 1 obj
5 :- :- PUNCT : _ 1 punct
6 not not PART RB _ 7 advmod
7 goal goal NOUN NN _ 1 parataxis
8 . . PUNCT . _ 1 punct
9 #show #show SYM NFP _ 1 dep
10 . . PUNCT . _ 1 punct
"""

ASP_ATTACK_IN_A_NAME = """
# text = give Foo(X):-bar the apple
1 give give VERB VB _ 0 root
2 Foo(X):-bar Foo(X):-bar PROPN NNP _ 1 iobj
3 the the DET DT _ 4 det
4 apple apple NOUN NN _ 1 obj
"""


def _understander(conllu: str) -> tuple[Understander, FakeParser]:
    fake = FakeParser(parse_from_conllu(conllu))
    return Understander(fake, lexicon()), fake


def test_empty_input_gets_a_clear_reply_without_parsing() -> None:
    understander, fake = _understander(BRING_ME_A_COKE)
    result = understander.understand("")
    assert result.error is not None and "command" in result.error and fake.calls == []


def test_whitespace_only_input_gets_a_clear_reply() -> None:
    understander, fake = _understander(BRING_ME_A_COKE)
    assert understander.understand(" \t\n ").error is not None and fake.calls == []


def test_five_thousand_characters_are_refused_as_too_long_without_parsing() -> None:
    understander, fake = _understander(BRING_ME_A_COKE)
    result = understander.understand("bring me a coke " * 320)
    assert result.error is not None and "too long" in result.error and fake.calls == []


def test_control_characters_are_removed_before_parsing() -> None:
    understander, fake = _understander(BRING_ME_A_COKE)
    understander.understand("bring\x00 me\x1b[31m a\u200b coke\x7f")
    assert fake.calls == ["bring me [31m a coke"]


def test_unusual_unicode_is_normalised() -> None:
    assert clean_text("ｂｒｉｎｇ me a ｃｏｋｅ\u00a0now") == "bring me a coke now"


def test_punctuation_only_input_is_not_parsed() -> None:
    understander, fake = _understander(BRING_ME_A_COKE)
    assert understander.understand("?!?! ...").error is not None and fake.calls == []


def test_gibberish_gets_a_reply_saying_what_the_robot_can_do() -> None:
    result = understand(GIBBERISH)
    assert result.error is not None and "I can get" in result.error and result.frames == ()


def test_an_unknown_noun_to_fetch_is_a_new_kind_of_thing() -> None:
    result = understand(BRING_ME_A_UNICORN)
    assert result.error is None and result.new_kinds == ("unicorn",)
    assert result.frames[0].object == "unicorn"


def test_an_unknown_word_where_a_place_should_be_is_named_back() -> None:
    result = understand(BRING_A_COKE_FROM_THE_BLORP)
    assert result.error == "I don't know what 'blorp' is, so I can't help with that."


def test_putting_furniture_somewhere_is_impossible() -> None:
    result = understand(PUT_THE_SOFA_IN_THE_CUP)
    assert result.error is not None and "sofa" in result.error


def test_putting_something_in_an_apple_is_impossible() -> None:
    result = understand(PUT_THE_CUP_IN_THE_APPLE)
    assert result.error is not None and "not a place" in result.error


def test_an_absurd_count_is_refused() -> None:
    result = understand(GIVE_MARY_A_BILLION_APPLES)
    assert result.error is not None and "1000000000" in result.error


def test_an_unsupported_request_is_an_error_not_a_wrong_frame() -> None:
    result = understand(TELL_ME_HOW_MANY_COKES)
    assert result.frames == () and result.error is not None and "tell" in result.error


def test_an_unknown_person_is_asked_about() -> None:
    result = understand(GIVE_LISA_THE_APPLE)
    assert result.clarify is not None and result.clarify.question == "Who is Lisa?"
    assert result.frames[0].goal == "lisa"


def test_a_put_without_a_place_asks_where() -> None:
    result = understand(PUT_THE_CUP_DOWN)
    assert result.clarify is not None and result.clarify.question == "Where should I put the cup?"


def test_asp_text_around_a_command_never_reaches_the_frames() -> None:
    result = understand(ASP_ATTACK)
    assert [f.to_json() for f in result.frames] == [
        {"action": "bring", "actor": "robot", "object": "coke", "source": None,
         "goal": "speaker", "modifiers": [{"attr": "determiner", "of": "coke",
                                            "value": "indefinite"}]}
    ]


def test_asp_text_as_a_name_is_refused() -> None:
    result = understand(ASP_ATTACK_IN_A_NAME)
    assert result.error is not None and result.frames == ()


def test_a_parser_failure_is_an_error_for_a_person() -> None:
    class Broken:
        def parse(self, text: str) -> Parse:
            raise RuntimeError("model exploded")

    result = Understander(Broken(), lexicon()).understand("bring me a coke")
    assert result.error is not None and result.error.startswith("I could not read")


def test_the_json_has_the_design_shape() -> None:
    data = understand(BRING_ME_A_COKE).to_json()
    assert set(data) == {"text", "frames", "clarify", "error"}
    assert data["frames"][0] == {
        "action": "bring", "actor": "robot", "object": "coke", "source": None,
        "goal": "speaker",
        "modifiers": [{"attr": "determiner", "of": "coke", "value": "indefinite"}],
    }


def test_input_of_exactly_max_chars_is_still_parsed() -> None:
    understander, fake = _understander(BRING_ME_A_COKE)
    text = "bring me a " + "c" * (MAX_CHARS - 11)
    understander.understand(text)
    assert len(text) == MAX_CHARS and fake.calls == [text]


GO_AWAY = """
# text = go away
1 go go VERB VB _ 0 root
2 away away ADV RB _ 1 advmod
"""


def test_a_move_without_a_place_asks_where_to_go() -> None:
    result = understand(GO_AWAY)
    assert result.clarify is not None and result.clarify.question == "Where should I go?"
