"""A bare noun ("bring me coke", "bring me cokes") is indefinite: one more of its kind,
not a reference to the known one Mary holds (asp/held_by_others.py, issue 14)."""

from __future__ import annotations

from pathlib import Path

import pytest
from nlu_helpers import read

from asp.goals import make_goal
from asp.held_by_others import held_by_others
from chatbot.nlu.understand import Understander
from kb.facts import Fact, Pred
from kb.frames import Attr
from kb.snapshot import KnowledgeSnapshot
from kb.store import KnowledgeBase
from kb.world import load_world

FLAT = Path(__file__).resolve().parents[2] / "transcripts" / "faults" / "worlds" / "flat.yaml"


def determiner(understander: Understander, text: str) -> object:
    result = read(understander, text)
    assert result.ok, result.to_json()
    frame = result.frames[-1]
    found = [m.value for m in frame.modifiers_of(frame.object or "") if m.attr is Attr.DETERMINER]
    return found[0] if found else None


@pytest.mark.parametrize("text", ["bring me coke", "bring me cokes", "get me water"])
def test_a_bare_mass_or_plural_noun_is_indefinite(understander: Understander, text: str) -> None:
    assert determiner(understander, text) == "indefinite"


def test_a_noun_with_the_stays_definite(understander: Understander) -> None:
    assert determiner(understander, "bring me the coke") == "definite"


def test_a_count_or_an_owner_says_no_determiner(understander: Understander) -> None:
    assert determiner(understander, "bring me two cokes") is None
    assert determiner(understander, "bring me my cup") is None


def test_a_pronoun_says_no_determiner_of_its_own(understander: Understander) -> None:
    assert determiner(understander, "grasp a cup and give it to Mary") is None


@pytest.fixture(scope="module")
def mary_has_every_coke() -> KnowledgeSnapshot:
    """The small flat of the fault transcripts, where Mary was seen holding every coke
    the robot knows of."""
    with KnowledgeBase.from_world(load_world(FLAT)) as kb:
        for coke in [e.id for e in kb.snapshot().of_type("coke")]:
            kb.believe(Fact(Pred.IS_HELD, (coke, "mary")), 1.0)
        snapshot = kb.snapshot()
    assert snapshot.of_type("coke")
    return snapshot


def refusal(understander: Understander, text: str, snapshot: KnowledgeSnapshot) -> str:
    frames = read(understander, text).frames
    return held_by_others(make_goal(frames, snapshot), snapshot, frames).refusal


def test_bring_me_coke_when_mary_has_every_known_one_is_any_coke_not_hers(
    understander: Understander, mary_has_every_coke: KnowledgeSnapshot
) -> None:
    # indefinite: not "Mary has the coke" (that one) but the only one known (issue 14)
    assert refusal(understander, "bring me coke", mary_has_every_coke).startswith(
        "Mary has the only coke I know of"
    )


def test_bring_me_the_coke_when_mary_has_it_is_refused_with_who_has_it(
    understander: Understander, mary_has_every_coke: KnowledgeSnapshot
) -> None:
    assert refusal(understander, "bring me the coke", mary_has_every_coke).startswith(
        "Mary has the coke"
    )
