"""Goal generation from frames: the rows of Table II, counts, attributes, bad input."""

from __future__ import annotations

import pytest
from asp_worlds import coke_on, fact, two_rooms

from asp.goals import Condition, GoalError, make_goal
from kb.facts import Pred
from kb.frames import Action, Attr, Frame, Modifier

MARY = [("mary", "female", "Mary")]


def test_get_means_the_robot_holds_it_assuming_it_is_at_the_source() -> None:
    goal = make_goal([Frame(Action.GET, object="coke", source="fridge")], two_rooms())
    assert goal.conditions == (Condition(Pred.IS_HELD, "coke", "robot"),)
    assert goal.assumptions[0].places == ("fridge",)


def test_give_means_the_person_holds_it() -> None:
    goal = make_goal([Frame(Action.GIVE, object="coke", goal="mary")], two_rooms(MARY))
    assert goal.conditions == (Condition(Pred.IS_HELD, "coke", "mary"),)
    assert goal.assumptions == ()


def test_bring_without_a_goal_delivers_to_the_speaker() -> None:
    goal = make_goal([Frame(Action.BRING, object="coke")], two_rooms())
    assert goal.conditions == (Condition(Pred.IS_HELD, "coke", "jamie"),)


def test_move_to_a_room_means_the_robot_is_in_it() -> None:
    goal = make_goal([Frame(Action.MOVE, goal="kitchen")], two_rooms())
    assert goal.conditions == (Condition(Pred.IN_ROOM, "robot", "kitchen"),)


def test_move_to_furniture_means_the_robot_is_near_it() -> None:
    goal = make_goal([Frame(Action.MOVE, goal="fridge")], two_rooms())
    assert goal.conditions == (Condition(Pred.IS_NEAR, "robot", "fridge"),)


def test_find_with_a_place_means_it_is_seen_there_assuming_it_is() -> None:
    goal = make_goal([Frame(Action.FIND, object="coke", source="fridge")], two_rooms())
    assert goal.conditions == (Condition(Pred.IS_PLACED, "coke", "fridge"),)
    assert goal.assumptions[0].places == ("fridge",)


def test_put_on_furniture_means_it_is_placed_there() -> None:
    goal = make_goal([Frame(Action.PUT, object="coke", goal="kitchen_table")], two_rooms())
    assert goal.conditions == (Condition(Pred.IS_PLACED, "coke", "kitchen_table"),)


def test_a_vague_room_source_lists_its_furniture_tables_first_for_drinks() -> None:
    goal = make_goal([Frame(Action.BRING, object="coke", source="kitchen")], two_rooms())
    assert goal.assumptions[0].places == ("kitchen_table", "fridge")


def test_a_number_becomes_the_count_of_the_wanted_things() -> None:
    frame = Frame(
        Action.GIVE, object="apple", goal="mary", modifiers=(Modifier(Attr.NUMBER, "apple", 2),)
    )
    assert make_goal([frame], two_rooms(MARY)).wanted[0].count == 2


def test_colour_and_size_become_constraints() -> None:
    mods = (Modifier(Attr.COLOUR, "cup", "red"), Modifier(Attr.SIZE, "cup", "big"))
    goal = make_goal([Frame(Action.BRING, object="cup", modifiers=mods)], two_rooms())
    assert goal.wanted[0].constraints == ((Pred.COLOUR, "red"), (Pred.SIZE, "big"))


def test_my_book_is_owned_by_the_speaker() -> None:
    mods = (Modifier(Attr.OWNER, "book", "speaker"),)
    goal = make_goal([Frame(Action.BRING, object="book", modifiers=mods)], two_rooms())
    assert goal.wanted[0].constraints == ((Pred.OWNER, "jamie"),)


def test_a_chained_command_gives_the_cup_it_grasped() -> None:
    frames = [
        Frame(Action.GET, object="cup"),
        Frame(Action.MOVE, goal="kitchen"),
        Frame(Action.GIVE, object="cup", goal="mary"),
    ]
    goal = make_goal(frames, two_rooms(MARY))
    assert goal.conditions == (Condition(Pred.IS_HELD, "cup", "mary"),)


def test_a_move_before_a_delivery_only_says_where_to_look() -> None:
    frames = [Frame(Action.MOVE, goal="kitchen"), Frame(Action.BRING, object="coke")]
    goal = make_goal(frames, two_rooms())
    assert goal.conditions == (Condition(Pred.IS_HELD, "coke", "jamie"),)
    assert goal.assumptions[0].room == "kitchen"


def test_a_move_after_a_delivery_is_where_the_robot_ends() -> None:
    frames = [Frame(Action.BRING, object="coke"), Frame(Action.MOVE, goal="kitchen")]
    goal = make_goal(frames, two_rooms())
    assert Condition(Pred.IN_ROOM, "robot", "kitchen") in goal.conditions


def test_two_deliveries_of_the_same_kind_want_different_things() -> None:
    frames = [
        Frame(Action.GIVE, object="apple", goal="mary"),
        Frame(Action.GIVE, object="apple", goal="jamie"),
    ]
    goal = make_goal(frames, two_rooms(MARY))
    assert [w.key for w in goal.wanted] == ["apple", "apple_2"]


@pytest.mark.parametrize("count", [0, 10**9, -1])
def test_a_count_of_nothing_or_too_many_is_refused(count: int) -> None:
    frame = Frame(Action.BRING, object="coke", modifiers=(Modifier(Attr.NUMBER, "coke", count),))
    with pytest.raises(GoalError):
        make_goal([frame], two_rooms())


def test_negation_is_refused() -> None:
    frame = Frame(Action.BRING, object="coke", modifiers=(Modifier(Attr.NEGATION, "coke", True),))
    with pytest.raises(GoalError, match="no coke"):
        make_goal([frame], two_rooms())


def test_a_thing_refused_beside_one_asked_for_leaves_the_one_asked_for() -> None:
    no_coke = Frame(Action.BRING, object="coke", modifiers=(Modifier(Attr.NEGATION, "coke", True),))
    goal = make_goal([no_coke, Frame(Action.BRING, object="cup")], two_rooms())
    assert [w.type for w in goal.wanted] == ["cup"]


def test_an_unknown_word_is_named_in_the_message() -> None:
    with pytest.raises(GoalError, match="unicorn"):
        make_goal([Frame(Action.BRING, object="unicorn")], two_rooms())


def test_contradictory_counts_are_refused() -> None:
    mods = (Modifier(Attr.NUMBER, "coke", 2), Modifier(Attr.NUMBER, "coke", 3))
    with pytest.raises(GoalError, match="2 and 3"):
        make_goal([Frame(Action.BRING, object="coke", modifiers=mods)], two_rooms())


def test_contradictory_colours_are_refused() -> None:
    mods = (Modifier(Attr.COLOUR, "cup", "red"), Modifier(Attr.COLOUR, "cup", "blue"))
    with pytest.raises(GoalError, match="both"):
        make_goal([Frame(Action.BRING, object="cup", modifiers=mods)], two_rooms())


def test_one_thing_given_to_two_people_is_refused() -> None:
    entities, facts = coke_on("fridge", "kitchen")
    frames = [
        Frame(Action.GIVE, object="coke1", goal="mary"),
        Frame(Action.GIVE, object="coke1", goal="jamie"),
    ]
    with pytest.raises(GoalError, match="both Mary and Jamie"):
        make_goal(frames, two_rooms(entities + MARY, facts))


def test_an_ambiguous_place_asks_which_one() -> None:
    world = two_rooms([("dining_table", "table")], [fact("inRoom", "dining_table", "study")])
    with pytest.raises(GoalError) as error:
        make_goal([Frame(Action.PUT, object="coke", goal="table")], world)
    assert error.value.candidates == ("dining_table", "kitchen_table")


def test_carrying_a_person_is_refused() -> None:
    with pytest.raises(GoalError, match="cannot carry"):
        make_goal([Frame(Action.BRING, object="jamie", goal="kitchen")], two_rooms())


def test_a_named_entity_is_wanted_as_itself() -> None:
    entities, facts = coke_on("fridge", "kitchen")
    goal = make_goal([Frame(Action.BRING, object="coke1")], two_rooms(entities, facts))
    assert goal.wanted[0].entity == "coke1"


def test_an_empty_command_is_refused() -> None:
    with pytest.raises(GoalError):
        make_goal([], two_rooms())


def test_the_counts_of_one_command_are_capped_together() -> None:
    six_apples = Modifier(Attr.NUMBER, "apple", 6)
    frames = [
        Frame(Action.GIVE, object="apple", goal="mary", modifiers=(six_apples,)),
        Frame(Action.BRING, object="coke", modifiers=(Modifier(Attr.NUMBER, "coke", 5),)),
    ]
    with pytest.raises(GoalError, match="that is 11 things; I carry one at a time"):
        make_goal(frames, two_rooms(MARY))


BOOKS = [("book_a", "book"), ("book_b", "book")]
BOOK_FACTS = [
    fact("isPlaced", "book_a", "desk"), fact("colour", "book_a", "blue"),
    fact("isPlaced", "book_b", "kitchen_table"), fact("colour", "book_b", "red"),
]
THE_BOOK = Modifier(Attr.DETERMINER, "book", "definite")


def test_the_thing_that_fits_several_known_ones_is_asked_about() -> None:
    with pytest.raises(GoalError) as asked:
        make_goal([Frame(Action.BRING, object="book", modifiers=(THE_BOOK,))],
                  two_rooms(BOOKS, BOOK_FACTS))
    assert asked.value.candidates == ("book_a", "book_b")
    assert "the blue book or the red book" in str(asked.value)


def test_a_thing_of_a_kind_is_any_of_the_known_ones() -> None:
    goal = make_goal([Frame(Action.BRING, object="book")], two_rooms(BOOKS, BOOK_FACTS))
    assert goal.conditions == (Condition(Pred.IS_HELD, "book", "jamie"),)


def test_a_place_said_narrows_the_thing_meant_to_one() -> None:
    frame = Frame(Action.BRING, object="book", source="desk", modifiers=(THE_BOOK,))
    goal = make_goal([frame], two_rooms(BOOKS, BOOK_FACTS))
    assert goal.assumptions[0].places == ("desk",)


def test_a_thing_someone_holds_is_not_one_meant() -> None:
    facts = [*BOOK_FACTS[2:], fact("isHeld", "book_a", "jamie"), fact("colour", "book_a", "blue")]
    goal = make_goal([Frame(Action.BRING, object="book", modifiers=(THE_BOOK,))],
                     two_rooms(BOOKS, facts))
    assert goal.wanted[0].type == "book"


def test_more_of_the_same_thing_to_the_same_end_adds_to_the_count() -> None:
    three = Modifier(Attr.NUMBER, "apple", 3)
    frames = [
        Frame(Action.PUT, object="apple", goal="kitchen_table", modifiers=(three,)),
        Frame(Action.PUT, object="apple", goal="kitchen_table",
              modifiers=(Modifier(Attr.NUMBER, "apple", 2),)),
    ]
    goal = make_goal(frames, two_rooms())
    assert [(w.type, w.count) for w in goal.wanted] == [("apple", 5)]


def test_two_things_of_a_kind_told_apart_are_two_to_hold() -> None:
    frames = [Frame(Action.GET, object="coke", modifiers=(Modifier(Attr.COLOUR, "coke", c),))
              for c in ("blue", "red")]
    with pytest.raises(GoalError, match="one hand"):
        make_goal(frames, two_rooms())


def test_a_get_said_again_with_the_same_quality_is_the_same_thing() -> None:
    said = (Modifier(Attr.COLOUR, "coke", "red"),)
    frames = [Frame(Action.GET, object="coke", modifiers=said),
              Frame(Action.PUT, object="coke", goal="fridge", modifiers=said)]
    goal = make_goal(frames, two_rooms())
    assert [c.pred for c in goal.conditions] == [Pred.IS_PLACED]
