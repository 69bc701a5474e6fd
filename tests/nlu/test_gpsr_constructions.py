"""RoboCup@Home GPSR constructions, read with the real stanza pipeline (shipped models).

One construction per test; the misparses these rules mend are also given as hand-made
trees, so a retrained parser that reads a sentence differently still tests the rule.
"""

from __future__ import annotations

from nlu_helpers import frames_of, mods, read, short, understand

from chatbot.nlu.understand import Understander


def test_gpsr_objects_and_furniture_words_name_house_types(understander: Understander) -> None:
    got = frames_of(understander, "Bring me a pear from the refrigerator")
    assert got == [("bring", "pear", "fridge", "speaker")]


def test_gpsr_categories_name_types(understander: Understander) -> None:
    got = frames_of(understander, "Give me a cleaning supply from the bedside table")
    assert got == [("give", "cleaning_supply", "nightstand", "speaker")]


def test_the_words_of_a_known_phrase_are_not_its_attributes(understander: Understander) -> None:
    result = read(understander, "Bring me an orange juice from the cupboard")
    assert [short(f) for f in result.frames] == [("bring", "juice", "cupboard", "speaker")]
    assert mods(result.frames[0]) == {("determiner", "juice", "indefinite")}


def test_a_participle_describing_the_recipient_is_no_task(understander: Understander) -> None:
    got = frames_of(
        understander, "Deliver the coke to the person raising their left arm in the kitchen"
    )
    assert got == [("give", "coke", None, "human")]


def test_the_words_of_a_person_description_are_not_things(understander: Understander) -> None:
    got = frames_of(understander, "Bring the apple to the person pointing to the left")
    assert got == [("bring", "apple", None, "human")]


def test_an_action_participle_describing_a_person_is_no_second_task(
    understander: Understander,
) -> None:
    got = frames_of(understander, "bring the cup to the person holding the remote")
    assert got == [("bring", "cup", None, "human")]


def test_gibberish_is_not_mistaken_for_an_unsupported_task(understander: Understander) -> None:
    result = read(understander, "asdf qwerty zxcv")
    assert result.error is not None and "asdf" not in result.error


def test_where_a_described_person_is_says_where_to_look(understander: Understander) -> None:
    got = frames_of(understander, "Look for the person raising their left arm in the kitchen")
    assert got == [("find", "human", "kitchen", None)]


def test_furniture_after_a_recipient_is_where_the_person_is(understander: Understander) -> None:
    got = frames_of(understander, "Give the apple to the woman sitting on the sofa")
    assert got == [("give", "apple", None, "female")]


def test_for_a_person_hung_on_the_object_is_the_recipient(understander: Understander) -> None:
    got = frames_of(understander, "get the cup for Alex from the kitchen table")
    assert got == [("bring", "cup", "kitchen_table", "alex")]


def test_each_of_two_objects_keeps_its_own_source(understander: Understander) -> None:
    got = frames_of(understander, "Bring me a fruit from the fridge and a snack from the cupboard")
    assert got == [
        ("bring", "fruit", "fridge", "speaker"), ("bring", "snack", "cupboard", "speaker")
    ]


def test_out_of_split_by_a_particle_is_still_the_source(understander: Understander) -> None:
    got = frames_of(
        understander, "Take the tomato soup out of the cupboard and place it on the counter"
    )
    assert got == [("get", "soup", "cupboard", None), ("put", "soup", None, "counter")]


def test_a_who_clause_says_where_the_person_is_not_the_thing(understander: Understander) -> None:
    got = frames_of(understander, "Deliver the juice to Mary, who is on the sofa")
    assert got == [("give", "juice", None, "mary")]


def test_the_trash_is_a_place_to_put_things(understander: Understander) -> None:
    got = frames_of(understander, "Get the sponge from the sink and put it in the trash")
    assert got == [("get", "sponge", "sink", None), ("put", "sponge", None, "trash_bin")]


def test_taking_a_person_somewhere_is_refused_as_guiding(understander: Understander) -> None:
    result = read(understander, "Take James from the counter to the study")
    assert result.error is not None and "guide" in result.error


def test_an_unknown_first_word_tagged_as_a_name_is_an_unsupported_task(
    understander: Understander,
) -> None:
    result = read(understander, "Salute Axel in the study and take them to the kitchen")
    assert result.error is not None and "salute" in result.error


def test_a_verb_read_into_a_known_name_is_an_unsupported_task(understander: Understander) -> None:
    result = read(understander, "Follow Alex")
    assert result.error is not None and "follow" in result.error


# The same rules on the misparses the shipped parser made of these sentences.

SALUTE_AS_A_NAME = """
# text = Salute Axel and take them to the kitchen
1 Salute Salute PROPN NNP _ 0 root
2 Axel Axel PROPN NNP _ 1 flat
3 and and CCONJ CC _ 4 cc
4 take take VERB VB _ 1 conj
5 them they PRON PRP _ 4 obj
6 to to ADP IN _ 8 case
7 the the DET DT _ 8 det
8 kitchen kitchen NOUN NN _ 4 obl
"""

POINTING_AS_THE_NOUN = """
# text = find the person pointing to the left in the kitchen
1 find find VERB VB _ 0 root
2 the the DET DT _ 4 det
3 person person NOUN NN _ 4 compound
4 pointing pointing NOUN NN _ 1 obj
5 to to ADP IN _ 7 case
6 the the DET DT _ 7 det
7 left left NOUN NN _ 1 obl
8 in in ADP IN _ 10 case
9 the the DET DT _ 10 det
10 kitchen kitchen NOUN NN _ 1 obl
"""

RAISING_ON_THE_VERB = """
# text = give the cup to the person raising their right arm
1 give give VERB VB _ 0 root
2 the the DET DT _ 3 det
3 cup cup NOUN NN _ 1 obj
4 to to ADP IN _ 6 case
5 the the DET DT _ 6 det
6 person person NOUN NN _ 1 obl
7 raising raise VERB VBG _ 1 advcl
8 their they PRON PRP$ _ 10 nmod:poss
9 right right ADJ JJ _ 10 amod
10 arm arm NOUN NN _ 7 obj
"""


def test_a_sentence_first_verb_tagged_propn_is_refused_by_name() -> None:
    result = understand(SALUTE_AS_A_NAME)
    assert result.error is not None and "salute" in result.error


def test_a_description_read_as_the_recipient_noun_still_names_a_person() -> None:
    result = understand(POINTING_AS_THE_NOUN)
    assert result.ok, result.to_json()
    assert [short(f) for f in result.frames] == [("find", "human", "kitchen", None)]


def test_a_describing_participle_hung_on_the_verb_is_no_unsupported_task() -> None:
    result = understand(RAISING_ON_THE_VERB)
    assert result.ok, result.to_json()
    assert [short(f) for f in result.frames] == [("give", "cup", None, "human")]
