"""The lexicon: words -> KB types, entities, actions, numbers, colours and sizes."""

from __future__ import annotations

from nlu_helpers import lexicon

from kb.frames import Action
from kb.lexicon import Lexicon, colour_of, number_value, size_of, verb_action
from kb.snapshot import Entity
from kb.types import TypeHierarchy


def test_a_type_name_is_known_with_its_top_type() -> None:
    sense = lexicon().sense("apple")
    assert sense is not None
    assert (sense.name, sense.top, sense.is_entity) == ("apple", "object", False)


def test_a_regular_plural_names_the_type_and_says_plural() -> None:
    sense = lexicon().sense("apples")
    assert sense is not None and sense.name == "apple" and sense.plural


def test_an_es_plural_names_the_type() -> None:
    sense = lexicon().sense("peaches")
    assert sense is not None and sense.name == "peach" and sense.plural


def test_an_es_plural_of_an_unknown_word_is_not_invented() -> None:
    assert lexicon().sense("mangoes") is None


def test_synonyms_map_to_type_names() -> None:
    names = [lexicon().sense(w) for w in ("refrigerator", "couch", "soda", "cola")]
    assert [s.name if s else None for s in names] == ["fridge", "sofa", "coke", "coke"]


def test_multiword_entity_names_map_to_their_ids() -> None:
    sense = lexicon().sense("Kitchen  Table")
    assert sense is not None and sense.name == "kitchen_table" and sense.is_entity


def test_a_persons_display_name_maps_to_their_id() -> None:
    sense = lexicon().sense("Mary")
    assert sense is not None and (sense.name, sense.top) == ("mary", "human")


def test_a_persons_gender_comes_from_their_type() -> None:
    assert lexicon().gender_of("mary") == "female"


def test_objects_are_not_named_by_their_ids() -> None:
    assert lexicon().sense("cup1") is None


def test_unknown_words_are_not_known() -> None:
    assert lexicon().sense("unicorn") is None


def test_a_new_worlds_furniture_is_understood() -> None:
    built = Lexicon.build(TypeHierarchy(), [Entity("garden_bench", "chair")])
    sense = built.sense("garden bench")
    assert sense is not None and sense.name == "garden_bench" and sense.top == "furniture"


def test_with_entity_teaches_a_new_person() -> None:
    taught = lexicon().with_entity(Entity("lisa", "human", "Lisa"), "female")
    sense = taught.sense("lisa")
    assert sense is not None and sense.name == "lisa" and taught.gender_of("lisa") == "female"


def test_verbs_map_to_primitives() -> None:
    got = [verb_action(v) for v in ("fetch", "grasp", "deliver", "navigate", "locate", "place")]
    assert got == [Action.BRING, Action.GET, Action.GIVE, Action.MOVE, Action.FIND, Action.PUT]


def test_particles_choose_the_primitive() -> None:
    assert verb_action("pick", "up") is Action.GET
    assert verb_action("look", "for") is Action.FIND


def test_a_word_that_is_not_an_action_has_no_primitive() -> None:
    assert verb_action("tell") is None


def test_number_words_spell_numbers() -> None:
    assert number_value(["two"]) == 2
    assert number_value(["a", "dozen"]) == 12
    assert number_value(["two", "hundred"]) == 200
    assert number_value(["a", "billion"]) == 1_000_000_000


def test_digits_are_numbers() -> None:
    assert number_value(["12"]) == 12


def test_a_word_that_is_not_a_number_spells_none() -> None:
    assert number_value(["apple"]) is None


def test_colour_and_size_adjectives_map_to_kb_values() -> None:
    assert (colour_of("Gray"), size_of("large"), size_of("tiny")) == ("grey", "big", "small")
