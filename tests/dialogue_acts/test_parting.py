"""Part of the task's things sent to another person: "give one of them to Alex"."""

from __future__ import annotations

import pytest

from chatbot.dialogue_acts.parting import part_sent_elsewhere
from chatbot.nlu.coref import Discourse
from chatbot.nlu.mentions import Mention, MentionKind
from kb.frames import SPEAKER, Action, Attr, Frame, Modifier
from kb.lexicon import Lexicon
from kb.store import KnowledgeBase
from kb.world import load_world

TWO_ORANGES_TO_MARY = (Frame(Action.BRING, object="orange", goal="mary",
                             modifiers=(Modifier(Attr.NUMBER, "orange", 2),)),)


@pytest.fixture(scope="module")
def lexicon() -> Lexicon:
    with KnowledgeBase.from_world(load_world(None)) as kb:
        return Lexicon.from_snapshot(kb.snapshot())


def _shares(frames: tuple[Frame, ...] | None) -> list[tuple[str | None, int]]:
    assert frames is not None
    return [(f.goal, next((int(m.value) for m in f.modifiers if m.attr is Attr.NUMBER), 1))
            for f in frames]


def test_one_of_them_to_another_leaves_the_rest_where_they_were_going(
    lexicon: Lexicon
) -> None:
    out = part_sent_elsewhere("actually give one of them to Alex", TWO_ORANGES_TO_MARY,
                              lexicon, Discourse())
    assert _shares(out) == [("mary", 1), ("alex", 1)]


def test_a_pronoun_names_the_person_said_before(lexicon: Lexicon) -> None:
    discourse = Discourse()
    discourse.remember(Mention(MentionKind.ENTITY, "James", 0, 1, "james", "human",
                               gender="male"))
    out = part_sent_elsewhere("bring one of them to him", TWO_ORANGES_TO_MARY, lexicon,
                              discourse)
    assert _shares(out) == [("mary", 1), ("james", 1)]


def test_as_many_as_there_are_is_no_part(lexicon: Lexicon) -> None:
    assert part_sent_elsewhere("give two of them to me", TWO_ORANGES_TO_MARY, lexicon,
                               Discourse()) is None


def test_a_command_of_its_own_is_no_part(lexicon: Lexicon) -> None:
    assert part_sent_elsewhere("give Alex an orange", TWO_ORANGES_TO_MARY, lexicon,
                               Discourse()) is None


def test_me_is_the_speaker(lexicon: Lexicon) -> None:
    out = part_sent_elsewhere("give one of them to me", TWO_ORANGES_TO_MARY, lexicon,
                              Discourse())
    assert _shares(out) == [("mary", 1), (SPEAKER, 1)]
