"""Fragments that share the task out or pick a part of it: "one for me and one for
James", "two oranges and an apple", "make James's a coke", "just one each", "use the
red cup" (issue 11)."""

from __future__ import annotations

import pytest

from chatbot.dialogue_acts.edits import edited
from chatbot.dialogue_acts.fragments import Mode, Part, read_fragment, with_qualities_joined
from chatbot.nlu.coref import Discourse
from kb.frames import SPEAKER, Action, Attr, Frame, Modifier
from kb.lexicon import Lexicon
from kb.snapshot import KnowledgeSnapshot
from kb.store import KnowledgeBase
from kb.world import load_world

TWO_BEERS_FOR_ME = Frame(Action.BRING, object="beer", goal=SPEAKER,
                         modifiers=(Modifier(Attr.NUMBER, "beer", 2),))
AN_ORANGE_FOR_MARY = Frame(Action.BRING, object="orange", goal="mary",
                           modifiers=(Modifier(Attr.DETERMINER, "orange", "indefinite"),))
AN_ORANGE_FOR_ALEX = Frame(Action.BRING, object="orange", goal="alex",
                           modifiers=(Modifier(Attr.DETERMINER, "orange", "indefinite"),))


@pytest.fixture(scope="module")
def world() -> tuple[Lexicon, KnowledgeSnapshot]:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        snapshot = kb.snapshot()
        return Lexicon.from_snapshot(snapshot), snapshot


def _edit(text: str, frames: tuple[Frame, ...], world: tuple[Lexicon, KnowledgeSnapshot]
          ) -> tuple[Frame, ...] | None:
    lexicon, snapshot = world
    fragment = read_fragment(text, lexicon, Discourse())
    assert fragment is not None, text
    return edited(fragment, frames, snapshot)


def _count(frame: Frame) -> int:
    return next((int(m.value) for m in frame.modifiers if m.attr is Attr.NUMBER), 1)


def test_one_for_each_person_shares_the_things_out(world: tuple[Lexicon, KnowledgeSnapshot]
                                                   ) -> None:
    out = _edit("one for me and one for James actually", (TWO_BEERS_FOR_ME,), world)
    assert out is not None
    assert [(f.object, f.goal, _count(f)) for f in out] == [("beer", SPEAKER, 1),
                                                             ("beer", "james", 1)]


def test_two_things_said_as_a_correction_are_two_frames(
    world: tuple[Lexicon, KnowledgeSnapshot]
) -> None:
    out = _edit("Sorry, two oranges and an apple.", (TWO_BEERS_FOR_ME,), world)
    assert out is not None
    assert [(f.object, _count(f)) for f in out] == [("orange", 2), ("apple", 1)]


def test_whose_part_picks_the_frame_for_that_person(
    world: tuple[Lexicon, KnowledgeSnapshot]
) -> None:
    out = _edit("hmm, make James's a coke", (TWO_BEERS_FOR_ME, a_beer_for("james")), world)
    assert out is not None
    assert [(f.object, f.goal) for f in out] == [("beer", SPEAKER), ("coke", "james")]


def test_mine_is_the_speakers_part(world: tuple[Lexicon, KnowledgeSnapshot]) -> None:
    out = _edit("make mine a pepsi", (AN_ORANGE_FOR_MARY, TWO_BEERS_FOR_ME), world)
    assert out is not None and [f.object for f in out] == ["orange", "pepsi"]


def test_a_count_each_is_said_of_every_part(world: tuple[Lexicon, KnowledgeSnapshot]) -> None:
    out = _edit("two each", (AN_ORANGE_FOR_MARY, AN_ORANGE_FOR_ALEX), world)
    assert out is not None and [_count(f) for f in out] == [2, 2]


def test_use_the_thing_names_the_thing_meant(world: tuple[Lexicon, KnowledgeSnapshot]) -> None:
    lexicon, _ = world
    fragment = read_fragment("Oh and use the red cup.", lexicon, Discourse())
    assert fragment is not None and fragment.mode is Mode.REPLACE
    assert [(s.part, s.name, s.colour) for s in fragment.said] == [(Part.THING, "cup", "red")]


def a_beer_for(person: str) -> Frame:
    return Frame(Action.BRING, object="beer", goal=person,
                 modifiers=(Modifier(Attr.DETERMINER, "beer", "indefinite"),))


def test_a_quality_said_apart_is_the_things_before_it(
    world: tuple[Lexicon, KnowledgeSnapshot]
) -> None:
    lexicon, _ = world
    fragment = read_fragment("and the book I meant is the blue one", lexicon, Discourse())
    assert fragment is not None
    joined = with_qualities_joined(fragment)
    assert [(s.part, s.name, s.colour) for s in joined.said] == [(Part.THING, "book", "blue")]


def test_one_said_for_another_person_is_one(world: tuple[Lexicon, KnowledgeSnapshot]) -> None:
    out = _edit("and one for James too", (TWO_BEERS_FOR_ME,), world)
    assert out is not None
    assert [(f.goal, _count(f)) for f in out] == [(SPEAKER, 2), ("james", 1)]


def test_a_person_and_a_count_for_another_are_two_more_shares(
    world: tuple[Lexicon, KnowledgeSnapshot]
) -> None:
    out = _edit("Alex as well, and two for me.", (AN_ORANGE_FOR_MARY,), world)
    assert out is not None
    assert [(f.goal, _count(f)) for f in out] == [("mary", 1), ("alex", 1), (SPEAKER, 2)]


def test_counts_for_people_share_the_task_out(world: tuple[Lexicon, KnowledgeSnapshot]) -> None:
    out = _edit("two for Mary and one for James", (TWO_BEERS_FOR_ME,), world)
    assert out is not None
    assert [(f.goal, _count(f)) for f in out] == [("mary", 2), ("james", 1)]
