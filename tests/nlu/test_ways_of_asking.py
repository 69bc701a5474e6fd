"""More ways people put a request, read with the real pipeline (one way a test)."""

from __future__ import annotations

from nlu_helpers import frames_of, read

from chatbot.nlu.understand import Understander


def test_glasses_are_a_kind_of_their_own_not_cups(understander: Understander) -> None:
    result = read(understander, "fetch my reading glasses")
    assert result.ok and result.new_kinds == ("glasses",) and result.corrections == ()


def test_go_meet_someone_is_meeting_them(understander: Understander) -> None:
    assert frames_of(understander, "go meet James at the dining table")[0][:2] == ("find", "james")


def test_coming_here_with_a_thing_is_bringing_it(understander: Understander) -> None:
    assert frames_of(understander, "robot come here with some water") == [
        ("bring", "water", None, "speaker")]


def test_what_was_lost_is_to_be_found(understander: Understander) -> None:
    assert frames_of(understander, "I've lost the remote")[0][:2] == ("find", "remote")


def test_dropping_a_thing_off_with_someone_is_handing_it(understander: Understander) -> None:
    assert frames_of(understander, "drop the coke off with Mary")[-1][1:] == ("coke", None, "mary")


def test_why_the_person_asks_is_no_part_of_the_task(understander: Understander) -> None:
    assert frames_of(understander, "go stand next to the sofa so I can find you") == [
        ("move", None, None, "sofa")]


def test_the_thing_that_is_on_a_place_is_the_thing_from_there(
    understander: Understander,
) -> None:
    assert frames_of(understander, "put the book that's on the desk on the bookshelf") == [
        ("put", "book", "desk", "bookshelf")]


def test_an_apology_for_asking_asks_nothing(understander: Understander) -> None:
    assert frames_of(understander, "Excuse me, I'd like an apple, please.") == [
        ("bring", "apple", None, "speaker")]


def test_first_then_without_a_comma_keeps_both_parts(understander: Understander) -> None:
    got = frames_of(understander, "bring me the apple first then the orange")
    assert [f[1] for f in got] == ["apple", "orange"]


def test_a_list_after_each_of_us_says_who_each_is(understander: Understander) -> None:
    got = frames_of(understander, "Get an orange for each of us - me, Mary and Alex.")
    assert sorted(str(f[3]) for f in got) == ["alex", "mary", "speaker"]


def test_a_count_said_after_the_things_is_their_count(understander: Understander) -> None:
    result = read(understander, "stick the apples on the counter, all three of them")
    assert result.ok and result.frames[0].modifiers_of("apple")[0].value == 3


def test_a_name_as_a_heading_then_a_thing_is_a_delivery(understander: Understander) -> None:
    assert frames_of(understander, "Mary - water. Thanks.") == [("bring", "water", None, "mary")]


def test_moving_two_things_to_two_places_is_two_placings(understander: Understander) -> None:
    got = frames_of(understander, "move the red book to the desk and the blue book to the bed")
    assert [f[3] for f in got] == ["desk", "bed"]


def test_both_things_are_two(understander: Understander) -> None:
    result = read(understander, "put both books on the desk")
    mods = result.frames[0].modifiers_of("book")
    assert [m.value for m in mods if m.attr.value == "number"] == [2]


def test_something_to_read_is_a_book(understander: Understander) -> None:
    assert frames_of(understander, "bring me something to read")[0][:2] == ("bring", "book")


def test_whoever_is_in_a_room_is_someone_there(understander: Understander) -> None:
    result = read(understander, "give the remote to whoever is in the living room")
    assert result.ok and result.frames[-1].goal not in ("speaker", None)  # a person there


def test_finding_out_where_someone_is_is_finding_them(understander: Understander) -> None:
    assert frames_of(understander, "could you find out where James is")[0][:2] == ("find", "james")


def test_a_thing_named_again_is_no_word_left_unread(understander: Understander) -> None:
    result = read(understander, "i need Jamies phone. thats me haha. my phone")
    assert result.ok and result.unread == ()
