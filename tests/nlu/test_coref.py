"""Pronouns resolve to the closest fitting mention, across sentences and turns."""

from __future__ import annotations

from nlu_helpers import frames, short, understand

from chatbot.nlu.coref import Discourse, Role
from chatbot.nlu.mentions import Mention, MentionKind

GRASP_A_CUP_GO_TO_THE_LIVING_ROOM_AND_GIVE_IT_TO_MARY = """
# text = grasp a cup, go to the living room and give it to Mary
1 grasp grasp VERB VB _ 0 root
2 a a DET DT _ 3 det
3 cup cup NOUN NN _ 1 obj
4 , , PUNCT , _ 5 punct
5 go go VERB VB _ 1 dep
6 to to ADP IN _ 9 case
7 the the DET DT _ 9 det
8 living living ADJ JJ _ 9 amod
9 room room NOUN NN _ 5 obl
10 and and CCONJ CC _ 11 cc
11 give give VERB VB _ 1 conj
12 it it PRON PRP _ 11 obj
13 to to ADP IN _ 14 case
14 Mary Mary PROPN NNP _ 11 obl
"""

FIND_MARY = """
# text = find Mary
1 find find VERB VB _ 0 root
2 Mary Mary PROPN NNP _ 1 obj
"""

FIND_JAMES = """
# text = find James
1 find find VERB VB _ 0 root
2 James James PROPN NNP _ 1 obj
"""

GIVE_HER_THE_APPLE = """
# text = give her the apple
1 give give VERB VB _ 0 root
2 her she PRON PRP Gender=Fem 1 iobj
3 the the DET DT _ 4 det
4 apple apple NOUN NN _ 1 obj
"""

BRING_HIM_HIS_CUP = """
# text = bring him his cup
1 bring bring VERB VB _ 0 root
2 him he PRON PRP _ 1 iobj
3 his he PRON PRP$ Poss=Yes 4 nmod:poss
4 cup cup NOUN NN _ 1 obj
"""

GO_TO_THE_KITCHEN_AND_LOOK_FOR_A_COKE_THERE = """
# text = go to the kitchen and look for a coke there
1 go go VERB VB _ 0 root
2 to to ADP IN _ 4 case
3 the the DET DT _ 4 det
4 kitchen kitchen NOUN NN _ 1 obl
5 and and CCONJ CC _ 6 cc
6 look look VERB VB _ 1 conj
7 for for ADP IN _ 9 case
8 a a DET DT _ 9 det
9 coke coke NOUN NN _ 6 obl
10 there there ADV RB _ 6 advmod
"""

PUT_IT_ON_THE_SOFA = """
# text = put it on the sofa
1 put put VERB VB _ 0 root
2 it it PRON PRP _ 1 obj
3 on on ADP IN _ 5 case
4 the the DET DT _ 5 det
5 sofa sofa NOUN NN _ 1 obl
"""

GET_TWO_APPLES = """
# text = get two apples
1 get get VERB VB _ 0 root
2 two two NUM CD _ 3 nummod
3 apples apple NOUN NNS Number=Plur 1 obj
"""

GIVE_THEM_TO_JAMES = """
# text = give them to James
1 give give VERB VB _ 0 root
2 them they PRON PRP _ 1 obj
3 to to ADP IN _ 4 case
4 James James PROPN NNP _ 1 obl
"""


def test_it_skips_the_room_for_the_movable_cup() -> None:
    found = frames(GRASP_A_CUP_GO_TO_THE_LIVING_ROOM_AND_GIVE_IT_TO_MARY)
    assert short(found[2]) == ("give", "cup", None, "mary")


def test_her_resolves_to_a_woman_from_an_earlier_turn() -> None:
    discourse = Discourse()
    frames(FIND_MARY, discourse)
    (frame,) = frames(GIVE_HER_THE_APPLE, discourse)
    assert frame.goal == "mary"


def test_her_skips_a_closer_man() -> None:
    discourse = Discourse()
    frames(FIND_MARY, discourse)
    frames(FIND_JAMES, discourse)
    (frame,) = frames(GIVE_HER_THE_APPLE, discourse)
    assert frame.goal == "mary"


def test_him_and_his_resolve_to_the_closest_man() -> None:
    discourse = Discourse()
    frames(FIND_MARY, discourse)
    frames(FIND_JAMES, discourse)
    (frame,) = frames(BRING_HIM_HIS_CUP, discourse)
    assert frame.goal == "james"
    assert {(m.attr.value, m.of, m.value) for m in frame.modifiers} == {("owner", "cup", "james")}


def test_there_resolves_to_the_last_place() -> None:
    found = frames(GO_TO_THE_KITCHEN_AND_LOOK_FOR_A_COKE_THERE)
    assert short(found[1]) == ("find", "coke", "kitchen", None)


def test_it_resolves_across_turns() -> None:
    discourse = Discourse()
    frames(GET_TWO_APPLES, discourse)
    (frame,) = frames(PUT_IT_ON_THE_SOFA, discourse)
    assert short(frame) == ("put", "apple", None, "sofa")


def test_them_resolves_to_the_plural_things() -> None:
    discourse = Discourse()
    frames(GET_TWO_APPLES, discourse)
    (frame,) = frames(GIVE_THEM_TO_JAMES, discourse)
    assert short(frame) == ("give", "apple", None, "james")


def test_a_pronoun_with_nothing_to_refer_to_asks() -> None:
    result = understand(GIVE_HER_THE_APPLE)
    assert result.clarify is not None and result.clarify.question == "Who do you mean by 'her'?"


def test_it_with_nothing_said_before_asks_what_it_is() -> None:
    result = understand(PUT_IT_ON_THE_SOFA)
    assert result.clarify is not None and result.clarify.question == "What do you mean by 'it'?"


def test_a_room_is_never_it() -> None:
    discourse = Discourse()
    room = Mention(MentionKind.ENTITY, "kitchen", 0, 1, "kitchen", "room")
    discourse.remember(room)
    pronoun = Mention(MentionKind.PRONOUN, "it", 0, 2)
    assert discourse.resolve(pronoun, Role.THING) is None


def test_the_speaker_is_not_remembered_as_an_antecedent() -> None:
    discourse = Discourse()
    discourse.remember(Mention(MentionKind.SPEAKER, "me", 0, 1, "speaker", "human"))
    assert discourse.mentions == []
