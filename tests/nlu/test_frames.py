"""Semantic analysis: UD parses (hand-made, EWT conventions, parser mistakes included) -> frames."""

from __future__ import annotations

from nlu_helpers import frames, mods, short

from chatbot.nlu.coref import Discourse
from chatbot.nlu.mentions import Mention, MentionKind

BRING_ME_A_COKE = """
# text = bring me a coke
1 bring bring VERB VB Mood=Imp 0 root
2 me I PRON PRP Case=Acc 1 iobj
3 a a DET DT _ 4 det
4 coke coke NOUN NN _ 1 obj
"""

BRING_ME_A_COKE_ME_AS_OBJ = """
# text = bring me a coke
1 bring bring VERB VB Mood=Imp 0 root
2 me I PRON PRP Case=Acc 1 obj
3 a a DET DT _ 4 det
4 coke coke NOUN NN _ 1 obj
"""

GIVE_MARY_TWO_APPLES_MARY_AS_OBJ = """
# text = give Mary two apples
1 give give VERB VB _ 0 root
2 Mary Mary PROPN NNP _ 1 obj
3 two two NUM CD _ 4 nummod
4 apples apple NOUN NNS Number=Plur 1 obj
"""

TAKE_BOOK_FROM_TABLE_TO_BOOKSHELF = """
# text = take this book from the table to the bookshelf
1 take take VERB VB _ 0 root
2 this this DET DT _ 3 det
3 book book NOUN NN _ 1 obj
4 from from ADP IN _ 6 case
5 the the DET DT _ 6 det
6 table table NOUN NN _ 1 obl
7 to to ADP IN _ 9 case
8 the the DET DT _ 9 det
9 bookshelf bookshelf NOUN NN _ 6 nmod
"""

GO_TO_THE_KITCHEN = """
# text = go to the kitchen
1 go go VERB VB _ 0 root
2 to to ADP IN _ 4 case
3 the the DET DT _ 4 det
4 kitchen kitchen NOUN NN _ 1 obl
"""

ROBOT_FIND_MARY_ROBOT_AS_ROOT = """
# text = Robot, find Mary
1 Robot robot PROPN NNP _ 0 root
2 , , PUNCT , _ 3 punct
3 find find VERB VB _ 1 parataxis
4 Mary Mary PROPN NNP _ 3 obj
"""

PUT_CUP_ON_DINING_TABLE = """
# text = put the cup on the dining table
1 put put VERB VB _ 0 root
2 the the DET DT _ 3 det
3 cup cup NOUN NN _ 1 obj
4 on on ADP IN _ 7 case
5 the the DET DT _ 7 det
6 dining dining NOUN NN _ 7 compound
7 table table NOUN NN _ 1 obl
"""

PICK_UP_BIG_RED_CUP_RED_AS_COMPOUND = """
# text = pick up the big red cup
1 pick pick VERB VB _ 0 root
2 up up ADP RP _ 1 compound:prt
3 the the DET DT _ 6 det
4 big big ADJ JJ _ 6 amod
5 red red NOUN NN _ 6 compound
6 cup cup NOUN NN _ 1 obj
"""

BRING_ME_MARYS_BOOK = """
# text = bring me Mary's book
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 Mary Mary PROPN NNP _ 5 nmod:poss
4 's 's PART POS _ 3 case
5 book book NOUN NN _ 1 obj
"""

BRING_ME_MARYS_BOOK_ONE_TOKEN = """
# text = bring me Mary's book
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 Mary's Mary's PROPN NNP _ 4 compound
4 book book NOUN NN _ 1 obj
"""

BRING_ME_MY_BOOK = """
# text = bring me my book
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 my my PRON PRP$ Poss=Yes 4 nmod:poss
4 book book NOUN NN _ 1 obj
"""

BRING_ALL_THE_APPLES = """
# text = bring all the apples
1 bring bring VERB VB _ 0 root
2 all all DET PDT _ 4 det:predet
3 the the DET DT _ 4 det
4 apples apple NOUN NNS Number=Plur 1 obj
"""

GET_ANY_CUP = """
# text = get any cup
1 get get VERB VB _ 0 root
2 any any DET DT _ 3 det
3 cup cup NOUN NN _ 1 obj
"""

DONT_BRING_THE_BEER = """
# text = don't bring the beer
1 do do AUX VB _ 3 aux
2 n't not PART RB _ 3 advmod
3 bring bring VERB VB _ 0 root
4 the the DET DT _ 5 det
5 beer beer NOUN NN _ 3 obj
"""

BRING_ME_NO_APPLES = """
# text = bring me no apples
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 no no DET DT _ 4 det
4 apples apple NOUN NNS Number=Plur 1 obj
"""

COULD_YOU_PLEASE_BRING_ME_A_COKE = """
# text = could you please bring me a coke
1 could could AUX MD _ 4 aux
2 you you PRON PRP _ 4 nsubj
3 please please INTJ UH _ 4 discourse
4 bring bring VERB VB _ 0 root
5 me I PRON PRP _ 4 iobj
6 a a DET DT _ 7 det
7 coke coke NOUN NN _ 4 obj
"""

I_WANT_YOU_TO_FETCH_THE_REMOTE = """
# text = I want you to fetch the remote
1 I I PRON PRP _ 2 nsubj
2 want want VERB VBP _ 0 root
3 you you PRON PRP _ 2 obj
4 to to PART TO _ 5 mark
5 fetch fetch VERB VB _ 2 xcomp
6 the the DET DT _ 7 det
7 remote remote NOUN NN _ 5 obj
"""

I_NEED_A_COKE = """
# text = I need a coke
1 I I PRON PRP _ 2 nsubj
2 need need VERB VBP _ 0 root
3 a a DET DT _ 4 det
4 coke coke NOUN NN _ 2 obj
"""

CAN_I_GET_A_COKE = """
# text = can I get a coke
1 can can AUX MD _ 3 aux
2 I I PRON PRP _ 3 nsubj
3 get get VERB VB _ 0 root
4 a a DET DT _ 5 det
5 coke coke NOUN NN _ 3 obj
"""

LOOK_FOR_THE_REMOTE_IN_THE_LIVING_ROOM = """
# text = look for the remote in the living room
1 look look VERB VB _ 0 root
2 for for ADP IN _ 4 case
3 the the DET DT _ 4 det
4 remote remote NOUN NN _ 1 obl
5 in in ADP IN _ 8 case
6 the the DET DT _ 8 det
7 living living NOUN NN _ 8 compound
8 room room NOUN NN _ 1 obl
"""

GO_TO_THE_LIVING_ROOM_LIVING_AS_HEAD = """
# text = go to the living room
1 go go VERB VB _ 0 root
2 to to ADP IN _ 4 case
3 the the DET DT _ 4 det
4 living live VERB VBG _ 1 advcl
5 room room NOUN NN _ 4 obj
"""

GO_KITCHEN_FIND_MARY_GIVE_HER_APPLE_PARATAXIS = """
# text = Go to the kitchen, find Mary and give her the apple
1 Go go VERB VB _ 0 root
2 to to ADP IN _ 4 case
3 the the DET DT _ 4 det
4 kitchen kitchen NOUN NN _ 1 obl
5 , , PUNCT , _ 6 punct
6 find find VERB VB _ 1 parataxis
7 Mary Mary PROPN NNP _ 6 obj
8 and and CCONJ CC _ 9 cc
9 give give VERB VB _ 6 conj
10 her she PRON PRP _ 9 iobj
11 the the DET DT _ 12 det
12 apple apple NOUN NN _ 9 obj
"""

BRING_A_COKE_AND_A_BEER = """
# text = bring me a coke and a beer
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 a a DET DT _ 4 det
4 coke coke NOUN NN _ 1 obj
5 and and CCONJ CC _ 7 cc
6 a a DET DT _ 7 det
7 beer beer NOUN NN _ 4 conj
"""

BRING_A_COUPLE_OF_APPLES = """
# text = bring me a couple of apples
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 a a DET DT _ 4 det
4 couple couple NOUN NN _ 1 obj
5 of of ADP IN _ 6 case
6 apples apple NOUN NNS _ 4 nmod
"""

GIVE_MARY_3_ORANGES = """
# text = give Mary 3 oranges
1 give give VERB VB _ 0 root
2 Mary Mary PROPN NNP _ 1 iobj
3 3 3 NUM CD _ 4 nummod
4 oranges orange NOUN NNS _ 1 obj
"""

MOVE_THE_CAN_OF_PEPSI_CAN_AS_AUX = """
# text = move the can of pepsi to the kitchen table
1 move move VERB VB _ 0 root
2 the the DET DT _ 5 det
3 can can AUX MD _ 5 aux
4 of of ADP IN _ 5 case
5 pepsi pepsi NOUN NN _ 1 obl
6 to to ADP IN _ 9 case
7 the the DET DT _ 9 det
8 kitchen kitchen NOUN NN _ 9 compound
9 table table NOUN NN _ 1 obl
"""

BRING_THE_ORANGE_THAT_IS_IN_THE_FRIDGE_RELCL_ON_VERB = """
# text = bring me the small orange that is in the fridge
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 the the DET DT _ 5 det
4 small small ADJ JJ _ 5 amod
5 orange orange NOUN NN _ 1 obj
6 that that PRON WDT _ 10 nsubj
7 is be AUX VBZ _ 10 cop
8 in in ADP IN _ 10 case
9 the the DET DT _ 10 det
10 fridge fridge NOUN NN _ 1 acl:relcl
"""

BRING_ME_THE_CUP_ON_THE_KITCHEN_TABLE = """
# text = bring me the cup on the kitchen table
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 the the DET DT _ 4 det
4 cup cup NOUN NN _ 1 obj
5 on on ADP IN _ 8 case
6 the the DET DT _ 8 det
7 kitchen kitchen NOUN NN _ 8 compound
8 table table NOUN NN _ 4 nmod
"""

ENTER_THE_BEDROOM = """
# text = enter the bedroom
1 enter enter VERB VB _ 0 root
2 the the DET DT _ 3 det
3 bedroom bedroom NOUN NN _ 1 obj
"""

COME_HERE = """
# text = come here
1 come come VERB VB _ 0 root
2 here here ADV RB _ 1 advmod
"""

PUT_THE_BOWL_ON_TOP_OF_THE_CUPBOARD = """
# text = put the bowl on top of the cupboard
1 put put VERB VB _ 0 root
2 the the DET DT _ 3 det
3 bowl bowl NOUN NN _ 1 obj
4 on on ADP IN _ 5 case
5 top top NOUN NN _ 1 obl
6 of of ADP IN _ 8 case
7 the the DET DT _ 8 det
8 cupboard cupboard NOUN NN _ 5 nmod
"""

GRAB_THE_SODA_FROM_THE_REFRIGERATOR = """
# text = grab the soda from the refrigerator
1 grab grab VERB VB _ 0 root
2 the the DET DT _ 3 det
3 soda soda NOUN NN _ 1 obj
4 from from ADP IN _ 6 case
5 the the DET DT _ 6 det
6 refrigerator refrigerator NOUN NN _ 1 obl
"""

BRING_A_COKE_FOR_MARY = """
# text = bring a coke for Mary
1 bring bring VERB VB _ 0 root
2 a a DET DT _ 3 det
3 coke coke NOUN NN _ 1 obj
4 for for ADP IN _ 5 case
5 Mary Mary PROPN NNP _ 1 obl
"""

TAKE_THE_CUP_TO_MARY = """
# text = take the cup to Mary
1 take take VERB VB _ 0 root
2 the the DET DT _ 3 det
3 cup cup NOUN NN _ 1 obj
4 to to ADP IN _ 5 case
5 Mary Mary PROPN NNP _ 1 obl
"""

SEARCH_THE_KITCHEN_FOR_THE_CUP = """
# text = search the kitchen for the cup
1 search search VERB VB _ 0 root
2 the the DET DT _ 3 det
3 kitchen kitchen NOUN NN _ 1 obj
4 for for ADP IN _ 6 case
5 the the DET DT _ 6 det
6 cup cup NOUN NN _ 1 obl
"""

WHERE_IS_MARY = """
# text = where is Mary
1 where where ADV WRB _ 0 root
2 is be AUX VBZ _ 1 cop
3 Mary Mary PROPN NNP _ 1 nsubj
"""


def test_bring_me_a_coke_brings_a_coke_to_the_speaker() -> None:
    (frame,) = frames(BRING_ME_A_COKE)
    assert short(frame) == ("bring", "coke", None, "speaker")
    assert frame.actor == "robot"


def test_me_parsed_as_a_second_object_is_still_the_recipient() -> None:
    (frame,) = frames(BRING_ME_A_COKE_ME_AS_OBJ)
    assert short(frame) == ("bring", "coke", None, "speaker")


def test_give_mary_two_apples_with_mary_as_obj_gives_her_two_apples() -> None:
    (frame,) = frames(GIVE_MARY_TWO_APPLES_MARY_AS_OBJ)
    assert short(frame) == ("give", "apple", None, "mary")
    assert mods(frame) == {("number", "apple", 2)}


def test_take_from_a_table_to_furniture_is_a_put_with_source_and_goal() -> None:
    (frame,) = frames(TAKE_BOOK_FROM_TABLE_TO_BOOKSHELF)
    assert short(frame) == ("put", "book", "table", "bookshelf")


def test_go_to_the_kitchen_moves_there() -> None:
    (frame,) = frames(GO_TO_THE_KITCHEN)
    assert short(frame) == ("move", None, None, "kitchen")


def test_robot_taken_as_root_of_robot_find_mary_still_finds_mary() -> None:
    (frame,) = frames(ROBOT_FIND_MARY_ROBOT_AS_ROOT)
    assert short(frame) == ("find", "mary", None, None)


def test_put_the_cup_on_the_dining_table_names_the_table_entity() -> None:
    (frame,) = frames(PUT_CUP_ON_DINING_TABLE)
    assert short(frame) == ("put", "cup", None, "dining_table")


def test_pick_up_with_red_as_compound_gets_a_big_red_cup() -> None:
    (frame,) = frames(PICK_UP_BIG_RED_CUP_RED_AS_COMPOUND)
    assert short(frame) == ("get", "cup", None, None)
    assert mods(frame) >= {("size", "cup", "big"), ("colour", "cup", "red")}


def test_a_possessive_name_becomes_the_owner() -> None:
    (frame,) = frames(BRING_ME_MARYS_BOOK)
    assert mods(frame) == {("owner", "book", "mary")}


def test_a_possessive_left_as_one_token_still_becomes_the_owner() -> None:
    (frame,) = frames(BRING_ME_MARYS_BOOK_ONE_TOKEN)
    assert mods(frame) == {("owner", "book", "mary")}


def test_my_makes_the_speaker_the_owner() -> None:
    (frame,) = frames(BRING_ME_MY_BOOK)
    assert mods(frame) == {("owner", "book", "speaker")}


def test_the_and_this_are_definite_determiners() -> None:
    (frame,) = frames(TAKE_BOOK_FROM_TABLE_TO_BOOKSHELF)
    assert ("determiner", "book", "definite") in mods(frame)
    assert ("determiner", "table", "definite") in mods(frame)


def test_a_is_an_indefinite_determiner() -> None:
    (frame,) = frames(BRING_ME_A_COKE)
    assert mods(frame) == {("determiner", "coke", "indefinite")}


def test_any_is_an_indefinite_determiner() -> None:
    (frame,) = frames(GET_ANY_CUP)
    assert mods(frame) == {("determiner", "cup", "indefinite")}


def test_all_is_the_all_determiner() -> None:
    (frame,) = frames(BRING_ALL_THE_APPLES)
    assert ("determiner", "apple", "all") in mods(frame)


def test_named_entities_carry_no_determiner() -> None:
    (frame,) = frames(GO_TO_THE_KITCHEN)
    assert frame.modifiers == ()


def test_dont_negates_the_object() -> None:
    (frame,) = frames(DONT_BRING_THE_BEER)
    assert ("negation", "beer", True) in mods(frame)


def test_no_before_a_noun_negates_it() -> None:
    (frame,) = frames(BRING_ME_NO_APPLES)
    assert ("negation", "apple", True) in mods(frame)


def test_could_you_please_is_looked_through() -> None:
    (frame,) = frames(COULD_YOU_PLEASE_BRING_ME_A_COKE)
    assert short(frame) == ("bring", "coke", None, "speaker")


def test_i_want_you_to_wraps_the_real_command() -> None:
    (frame,) = frames(I_WANT_YOU_TO_FETCH_THE_REMOTE)
    assert short(frame) == ("bring", "remote", None, "speaker")


def test_i_need_a_coke_is_a_request_to_bring_one() -> None:
    (frame,) = frames(I_NEED_A_COKE)
    assert short(frame) == ("bring", "coke", None, "speaker")


def test_can_i_get_is_a_request_to_bring() -> None:
    (frame,) = frames(CAN_I_GET_A_COKE)
    assert short(frame) == ("bring", "coke", None, "speaker")


def test_look_for_finds_the_object_with_the_room_as_source() -> None:
    (frame,) = frames(LOOK_FOR_THE_REMOTE_IN_THE_LIVING_ROOM)
    assert short(frame) == ("find", "remote", "living_room", None)


def test_living_parsed_as_a_verb_heading_room_still_names_the_living_room() -> None:
    (frame,) = frames(GO_TO_THE_LIVING_ROOM_LIVING_AS_HEAD)
    assert short(frame) == ("move", None, None, "living_room")


def test_chained_clauses_attached_as_parataxis_give_one_frame_each() -> None:
    found = frames(GO_KITCHEN_FIND_MARY_GIVE_HER_APPLE_PARATAXIS)
    assert [short(f) for f in found] == [
        ("move", None, None, "kitchen"),
        ("find", "mary", "kitchen", None),  # found where the robot went: person_places.py
        ("give", "apple", None, "mary"),
    ]


def test_coordinated_objects_give_one_frame_each() -> None:
    found = frames(BRING_A_COKE_AND_A_BEER)
    assert [short(f) for f in found] == [
        ("bring", "coke", None, "speaker"),
        ("bring", "beer", None, "speaker"),
    ]


def test_a_couple_of_is_two() -> None:
    (frame,) = frames(BRING_A_COUPLE_OF_APPLES)
    assert frame.object == "apple"
    assert ("number", "apple", 2) in mods(frame)


def test_digits_are_numbers() -> None:
    (frame,) = frames(GIVE_MARY_3_ORANGES)
    assert mods(frame) == {("number", "orange", 3)}


def test_can_read_as_an_auxiliary_still_leaves_pepsi_the_object() -> None:
    (frame,) = frames(MOVE_THE_CAN_OF_PEPSI_CAN_AS_AUX)
    assert short(frame) == ("put", "pepsi", None, "kitchen_table")


def test_a_relative_clause_hung_on_the_verb_still_gives_the_source() -> None:
    (frame,) = frames(BRING_THE_ORANGE_THAT_IS_IN_THE_FRIDGE_RELCL_ON_VERB)
    assert short(frame) == ("bring", "orange", "fridge", "speaker")
    assert ("size", "orange", "small") in mods(frame)


def test_a_place_said_on_the_object_is_its_source() -> None:
    (frame,) = frames(BRING_ME_THE_CUP_ON_THE_KITCHEN_TABLE)
    assert short(frame) == ("bring", "cup", "kitchen_table", "speaker")


def test_enter_takes_the_room_as_goal() -> None:
    (frame,) = frames(ENTER_THE_BEDROOM)
    assert short(frame) == ("move", None, None, "bedroom")


def test_come_here_moves_to_the_speaker() -> None:
    (frame,) = frames(COME_HERE)
    assert short(frame) == ("move", None, None, "speaker")


def test_on_top_of_names_the_furniture_underneath() -> None:
    (frame,) = frames(PUT_THE_BOWL_ON_TOP_OF_THE_CUPBOARD)
    assert short(frame) == ("put", "bowl", None, "cupboard")


def test_synonyms_map_to_kb_names() -> None:
    (frame,) = frames(GRAB_THE_SODA_FROM_THE_REFRIGERATOR)
    assert short(frame) == ("get", "coke", "fridge", None)


def test_for_a_person_makes_them_the_recipient() -> None:
    (frame,) = frames(BRING_A_COKE_FOR_MARY)
    assert short(frame) == ("bring", "coke", None, "mary")


def test_take_to_a_person_is_a_bring() -> None:
    (frame,) = frames(TAKE_THE_CUP_TO_MARY)
    assert short(frame) == ("bring", "cup", None, "mary")


def test_search_a_room_for_a_thing_finds_the_thing_there() -> None:
    (frame,) = frames(SEARCH_THE_KITCHEN_FOR_THE_CUP)
    assert short(frame) == ("find", "cup", "kitchen", None)


def test_where_is_a_person_is_a_find() -> None:
    (frame,) = frames(WHERE_IS_MARY)
    assert short(frame) == ("find", "mary", None, None)


BRING_ME_A_COKE_COKE_UNDER_ME = """
# text = bring me a coke
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 obj
3 a a DET DT _ 4 det
4 coke coke NOUN NN _ 2 appos
"""

GIVE_MARY_APPLES_MARY_AS_COMPOUND = """
# text = give Mary apples
1 give give VERB VB _ 0 root
2 Mary Mary PROPN NNP _ 3 compound
3 apples apple NOUN NNS _ 1 obj
"""


def test_a_thing_hung_under_the_recipient_is_still_the_object() -> None:
    (frame,) = frames(BRING_ME_A_COKE_COKE_UNDER_ME)
    assert short(frame) == ("bring", "coke", None, "speaker")


def test_a_recipient_parsed_as_a_compound_of_the_object_is_still_the_recipient() -> None:
    (frame,) = frames(GIVE_MARY_APPLES_MARY_AS_COMPOUND)
    assert short(frame) == ("give", "apple", None, "mary")


I_WOULD_LIKE_A_GLASS_OF_WATER = """
# text = I would like a glass of water
1 I I PRON PRP _ 3 nsubj
2 would would AUX MD _ 3 aux
3 like like VERB VB _ 0 root
4 a a DET DT _ 5 det
5 glass glass NOUN NN _ 3 obj
6 of of ADP IN _ 7 case
7 water water NOUN NN _ 5 nmod
"""

BRING_ME_THE_CUP_OF_MARY = """
# text = bring me the cup of Mary
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 the the DET DT _ 4 det
4 cup cup NOUN NN _ 1 obj
5 of of ADP IN _ 6 case
6 Mary Mary PROPN NNP _ 4 nmod
"""


def test_a_container_of_a_known_thing_means_the_thing() -> None:
    (frame,) = frames(I_WOULD_LIKE_A_GLASS_OF_WATER)
    assert short(frame) == ("bring", "water", None, "speaker")


def test_a_container_of_a_person_is_the_persons_container() -> None:
    (frame,) = frames(BRING_ME_THE_CUP_OF_MARY)
    assert frame.object == "cup" and ("owner", "cup", "mary") in mods(frame)


GO_AND_GET_ME_A_COKE = """
# text = go and get me a coke
1 go go VERB VB _ 0 root
2 and and CCONJ CC _ 3 cc
3 get get VERB VB _ 1 conj
4 me I PRON PRP _ 3 iobj
5 a a DET DT _ 6 det
6 coke coke NOUN NN _ 3 obj
"""


def test_a_bare_go_before_another_action_adds_no_frame() -> None:
    (frame,) = frames(GO_AND_GET_ME_A_COKE)
    assert short(frame) == ("bring", "coke", None, "speaker")


GRAB_A_WATER_OUT_OF_THE_FRIDGE_OUT_AS_ADVERB = """
# text = grab a water out of the fridge
1 grab grab VERB VB _ 0 root
2 a a DET DT _ 3 det
3 water water NOUN NN _ 1 obj
4 out out ADV RB _ 1 advmod
5 of of ADP IN _ 7 case
6 the the DET DT _ 7 det
7 fridge fridge NOUN NN _ 1 obl
"""

GRAB_A_COKE_AND_A_BEER_FROM_THE_CUPBOARD_ON_THE_BEER = """
# text = grab a coke and a beer from the cupboard
1 grab grab VERB VB _ 0 root
2 a a DET DT _ 3 det
3 coke coke NOUN NN _ 1 obj
4 and and CCONJ CC _ 6 cc
5 a a DET DT _ 6 det
6 beer beer NOUN NN _ 3 conj
7 from from ADP IN _ 9 case
8 the the DET DT _ 9 det
9 cupboard cupboard NOUN NN _ 6 nmod
"""


def test_of_the_fridge_after_an_object_is_the_source() -> None:
    (frame,) = frames(GRAB_A_WATER_OUT_OF_THE_FRIDGE_OUT_AS_ADVERB)
    assert short(frame) == ("get", "water", "fridge", None)


def test_a_place_on_the_last_conjunct_is_the_source_of_each() -> None:
    found = frames(GRAB_A_COKE_AND_A_BEER_FROM_THE_CUPBOARD_ON_THE_BEER)
    assert [short(f) for f in found] == [("get", "coke", "cupboard", None),
                                         ("get", "beer", "cupboard", None)]


# Parses below are what an under-trained tagger and parser really produced.
GIVE_MARY_TWO_APPLES_NAME_AND_NUMBER_AS_VERBS = """
# text = give Mary two apples
1 give give VERB VB _ 0 root
2 Mary Mary VERB VB _ 1 xcomp
3 two two VERB VB _ 1 xcomp
4 apples apple NOUN NNS _ 1 obj
"""

GIVE_IT_TO_MARY_IT_AS_IOBJ_TO_AS_MARK = """
# text = give it to Mary
1 give give VERB VB _ 0 root
2 it it PRON PRP _ 1 iobj
3 to to PART TO _ 4 mark
4 Mary mary NOUN NN _ 1 obj
"""

PICK_UP_THE_RED_CUP_UP_AS_CASE = """
# text = pick up the red cup
1 pick pick VERB VB _ 0 root
2 up up ADP IN _ 5 case
3 the the DET DT _ 5 det
4 red red NOUN NN _ 5 compound
5 cup cup NOUN NN _ 1 obl
"""

I_WOULD_LIKE_A_GLASS_OF_WATER_WATER_ON_THE_VERB = """
# text = I would like a glass of water
1 I I PRON PRP _ 3 nsubj
2 would would AUX MD _ 3 aux
3 like like VERB VB _ 0 root
4 a a DET DT _ 5 det
5 glass glass NOUN NN _ 3 obj
6 of of ADP IN _ 7 case
7 water water NOUN NN _ 3 obl
"""

GO_TO_THE_KITCHEN_AND_BRING_ME_A_COKE_FLAT = """
# text = go to the kitchen and bring me a coke
1 go go VERB VB _ 0 root
2 to to PART TO _ 4 mark
3 the the DET DT _ 4 det
4 kitchen kitchen NOUN NN _ 1 obj
5 and and CCONJ CC _ 6 cc
6 bring bring NOUN NN _ 1 obj
7 me I PRON PRP _ 1 obj
8 a a DET DT _ 9 det
9 coke coke NOUN NN _ 1 obl
"""


def test_a_name_and_a_number_tagged_as_verbs_are_still_the_recipient_and_count() -> None:
    (frame,) = frames(GIVE_MARY_TWO_APPLES_NAME_AND_NUMBER_AS_VERBS)
    assert short(frame) == ("give", "apple", None, "mary")
    assert mods(frame) == {("number", "apple", 2)}


def test_it_read_as_iobj_with_to_as_a_mark_is_still_the_thing_given() -> None:
    (frame,) = frames(GIVE_IT_TO_MARY_IT_AS_IOBJ_TO_AS_MARK, _with_a_cup())
    assert short(frame) == ("give", "cup", None, "mary")


def test_a_particle_read_as_a_preposition_leaves_the_object() -> None:
    (frame,) = frames(PICK_UP_THE_RED_CUP_UP_AS_CASE)
    assert short(frame) == ("get", "cup", None, None) and ("colour", "cup", "red") in mods(frame)


def test_of_water_hung_on_the_verb_still_means_water() -> None:
    (frame,) = frames(I_WOULD_LIKE_A_GLASS_OF_WATER_WATER_ON_THE_VERB)
    assert short(frame) == ("bring", "water", None, "speaker")


def test_a_flat_tree_is_split_at_the_second_verb() -> None:
    found = frames(GO_TO_THE_KITCHEN_AND_BRING_ME_A_COKE_FLAT)
    assert [short(f) for f in found] == [("move", None, None, "kitchen"),
                                         ("bring", "coke", None, "speaker")]


def _with_a_cup() -> Discourse:
    discourse = Discourse()
    discourse.remember(Mention(MentionKind.TYPE, "cup", 0, 1, "cup", "object"))
    return discourse


GET_2_CUPS_2_AS_CCONJ = """
# text = get 2 cups
1 get get VERB VB _ 0 root
2 2 2 CCONJ CC _ 3 cc
3 cups cup NOUN NNS _ 1 obj
"""

BRING_ME_A_COKE_ME_AS_POSSESSIVE = """
# text = bring me a coke
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 4 nmod:poss
3 a a DET DT _ 4 det
4 coke coke NOUN NN _ 1 obj
"""

BRING_ME_A_COKE_AND_A_BEER_BEER_ON_THE_VERB = """
# text = bring me a coke and a beer
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 obj
3 a a DET DT _ 4 det
4 coke coke NOUN NN _ 1 obj
5 and and CCONJ CC _ 7 cc
6 a a DET DT _ 7 det
7 beer beer NOUN NN _ 1 obl
"""

WHERE_IS_MARY_MARY_AS_ROOT = """
# text = where is Mary
1 where where AUX MD _ 3 aux
2 is be AUX VBZ _ 3 cop
3 Mary mary NOUN NN _ 0 root
"""


def test_a_number_tagged_as_a_conjunction_still_counts() -> None:
    (frame,) = frames(GET_2_CUPS_2_AS_CCONJ)
    assert mods(frame) == {("number", "cup", 2)}


def test_me_parsed_as_a_possessive_is_the_recipient_not_the_owner() -> None:
    (frame,) = frames(BRING_ME_A_COKE_ME_AS_POSSESSIVE)
    assert short(frame) == ("bring", "coke", None, "speaker")
    assert mods(frame) == {("determiner", "coke", "indefinite")}


def test_a_second_object_with_its_own_and_is_a_conjunct() -> None:
    found = frames(BRING_ME_A_COKE_AND_A_BEER_BEER_ON_THE_VERB)
    assert [f.object for f in found] == ["coke", "beer"]


def test_where_is_with_the_name_as_root_finds_the_person() -> None:
    (frame,) = frames(WHERE_IS_MARY_MARY_AS_ROOT)
    assert short(frame) == ("find", "mary", None, None)


ROBOT_GO_TO_THE_KITCHEN_AND_FIND_THE_ORANGE_FIND_AS_POSSESSIVE = """
# text = Robot, go to the kitchen and find the orange
1 Robot robot NOUN NN _ 3 vocative
2 , , PUNCT , _ 1 punct
3 go go VERB VB _ 0 root
4 to to ADP IN _ 6 case
5 the the DET DT _ 6 det
6 kitchen kitchen NOUN NN _ 3 obl
7 and and CCONJ CC _ 8 cc
8 find find NOUN NN _ 10 nmod:poss
9 the the DET DT _ 10 det
10 orange orange NOUN NN _ 3 obl
"""

I_WANT_YOU_TO_BRING_ME_THE_REMOTE_YOU_AS_ROOT = """
# text = I want you to bring me the remote
1 I I PRON PRP _ 3 nsubj
2 want want AUX VBP _ 3 aux
3 you you PRON PRP _ 0 root
4 to to PART TO _ 5 mark
5 bring bring VERB VB _ 3 acl
6 me I PRON PRP _ 5 iobj
7 the the DET DT _ 8 det
8 remote remote NOUN NN _ 5 obj
"""

PICK_UP_THE_APPLE_FROM_THE_COUNTER_AND_DELIVER_IT_TO_MARY_TO_MARY_ON_COUNTER = """
# text = pick up the apple from the counter and deliver it to Mary
1 pick pick VERB VB _ 0 root
2 up up ADP RP _ 1 compound:prt
3 the the DET DT _ 4 det
4 apple apple NOUN NN _ 1 obj
5 from from ADP IN _ 7 case
6 the the DET DT _ 7 det
7 counter counter NOUN NN _ 1 obl
8 and and CCONJ CC _ 9 cc
9 deliver deliver VERB VB _ 1 conj
10 it it PRON PRP _ 9 obj
11 to to ADP IN _ 12 case
12 Mary Mary PROPN NNP _ 7 nmod
"""


def test_a_verb_read_as_a_possessive_is_a_verb_not_an_owner() -> None:
    found = frames(ROBOT_GO_TO_THE_KITCHEN_AND_FIND_THE_ORANGE_FIND_AS_POSSESSIVE)
    assert [short(f) for f in found] == [("move", None, None, "kitchen"),
                                         ("find", "orange", None, None)]


def test_an_infinitive_read_as_acl_is_still_the_command() -> None:
    (frame,) = frames(I_WANT_YOU_TO_BRING_ME_THE_REMOTE_YOU_AS_ROOT)
    assert short(frame) == ("bring", "remote", None, "speaker")


def test_a_goal_said_after_the_next_verb_is_not_the_first_verbs() -> None:
    found = frames(PICK_UP_THE_APPLE_FROM_THE_COUNTER_AND_DELIVER_IT_TO_MARY_TO_MARY_ON_COUNTER)
    assert [short(f) for f in found] == [("get", "apple", "counter", None),
                                         ("give", "apple", None, "mary")]
