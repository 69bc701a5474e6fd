"""Constructions from public GPSR commands (benchmarks/data/gpsr_public.jsonl), real pipeline.

One construction per test; each rule is also tested on a hand-made tree of the parse
the shipped parser made, so a retrained parser that reads a sentence differently still
tests the rule.
"""

from __future__ import annotations

from nlu_helpers import ENTITIES, frames_of, lexicon, read, short, understand

from chatbot.nlu.understand import Understander
from kb.lexicon import Lexicon
from kb.snapshot import Entity
from kb.types import TypeHierarchy


def test_the_person_a_thing_is_found_for_is_not_what_is_sought(
    understander: Understander,
) -> None:
    got = frames_of(understander, "go to the living room and find me a knife")
    assert got == [("move", None, None, "living_room"), ("find", "knife", None, None)]


def test_going_with_a_person_is_refused_as_following(understander: Understander) -> None:
    result = read(understander, "Go with Robin")
    assert result.error is not None and "go with" in result.error


def test_coming_with_the_speaker_is_refused_as_guiding(understander: Understander) -> None:
    result = read(understander, "come with me to the kitchen")
    assert result.error is not None and "come with" in result.error


def test_helping_another_person_is_an_unsupported_task(understander: Understander) -> None:
    result = read(understander, "Please help Michael get to bed")
    assert result.error is not None and "help" in result.error


def test_help_me_still_wraps_the_task(understander: Understander) -> None:
    assert frames_of(understander, "help me find the remote") == [("find", "remote", None, None)]


def test_a_capitalised_word_of_a_known_phrase_is_no_recipient(understander: Understander) -> None:
    got = frames_of(understander, "grasp the Energy drink and put it in the trash bin")
    assert got == [("get", "drink", None, None), ("put", "drink", None, "trash_bin")]


def test_the_room_said_before_table_names_the_furniture(understander: Understander) -> None:
    got = frames_of(understander, "take this milk to the dining room table")
    assert got == [("put", "milk", None, "dining_table")]


def test_gpsr_brand_words_name_the_type_they_are(understander: Understander) -> None:
    got = frames_of(understander, "Bring me the choco flakes out of the cabinet")
    assert got == [("bring", "cereal", "cupboard", "speaker")]


def test_furniture_synonyms_apply_only_where_the_house_has_the_furniture() -> None:
    without = Lexicon.build(TypeHierarchy(), [Entity("kitchen", "room")])
    assert without.sense("dinner table") is None
    sense = lexicon().sense("dinner table")
    assert sense is not None and sense.name == "dining_table"
    assert any(e.id == "dining_table" for e in ENTITIES)


# The same rules on the parses the shipped parser made of these sentences.

FIND_ME_A_KNIFE = """
# text = find me a knife
1 find find VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 a a DET DT _ 4 det
4 knife knife NOUN NN _ 1 obj
"""

GO_WITH_A_NAME = """
# text = Go with Robin
1 Go go VERB VB _ 0 root
2 with with ADP IN _ 3 case
3 Robin Robin PROPN NNP _ 1 obl
"""

HELP_A_NAME_GET = """
# text = Please help James get to bed
1 Please please INTJ UH _ 2 discourse
2 help help VERB VB _ 0 root
3 James James PROPN NNP _ 2 obj
4 get get VERB VB _ 2 xcomp
5 to to ADP IN _ 6 case
6 bed bed NOUN NN _ 4 obl
"""

CAPITALISED_COMPOUND = """
# text = grasp the Energy drink
1 grasp grasp VERB VB _ 0 root
2 the the DET DT _ 4 det
3 Energy energy NOUN NN _ 4 compound
4 drink drink NOUN NN _ 1 obj
"""


def test_a_benefactive_iobj_of_find_is_skipped_on_the_tree() -> None:
    result = understand(FIND_ME_A_KNIFE)
    assert [short(f) for f in result.frames] == [("find", "knife", None, None)]


def test_go_with_an_unknown_name_is_refused_on_the_tree() -> None:
    result = understand(GO_WITH_A_NAME)
    assert result.error is not None and "go with" in result.error


def test_help_with_a_person_as_object_is_refused_on_the_tree() -> None:
    result = understand(HELP_A_NAME_GET)
    assert result.error is not None and "help" in result.error


def test_a_compound_in_a_known_phrase_is_not_split_off_on_the_tree() -> None:
    result = understand(CAPITALISED_COMPOUND)
    assert [short(f) for f in result.frames] == [("get", "drink", None, None)]
